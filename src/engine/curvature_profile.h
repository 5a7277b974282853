#pragma once
// The Curvature panel's data: curvature (signed in 2-D) and, for a space curve, torsion against
// arc length, sampled along the whole curve, with the joints' arc lengths and the extremes.

#include "engine/piecewise_curve.h"

#include <vector>

namespace curves::engine {

struct ProfileSample {
    int segment = 0;
    double t = 0.0;
    double s = 0.0;      // arc length from the curve's start
    double kappa = 0.0;  // curvature(): signed in 2-D, its magnitude in 3-D
    double tau = 0.0;    // torsion(); 0 for a plane curve
};

struct CurvatureProfile {
    std::vector<ProfileSample> samples;  // in order along the curve, both ends included
    std::vector<double> joints;          // arc length at each joint between segments
    double length = 0.0;
    int minimum = -1, maximum = -1;  // samples of the least and greatest kappa (-1: no samples)
    bool spatial = false;            // a 3-D curve: torsion is meaningful
};

// At most about `maxSamples` samples (at least 2 and at most 64 a segment); the arc length of
// each is exact to arcLength()'s accuracy, not accumulated from chords.
[[nodiscard]] CurvatureProfile curvatureProfile(const PiecewiseCurve& curve, int maxSamples = 4000);

// The place at arc length s, interpolated between the samples around it (as exact as the
// samples are dense), and the arc length of a place, likewise.
struct ProfilePlace {
    int segment = 0;
    double t = 0.0;
};
[[nodiscard]] ProfilePlace placeAtLength(const CurvatureProfile& profile, double s);
[[nodiscard]] double lengthAtPlace(const CurvatureProfile& profile, int segment, double t);

}  // namespace curves::engine
