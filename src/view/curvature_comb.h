#pragma once
// The curvature comb of a run of segments as the canvas draws it: needles along the normal, of
// length curvature x scale, spaced evenly on screen (about `spacingPixels` apart at the current
// zoom, however long or short the segments are), and the envelope joining their tips. At each
// joint both sides are sampled, so a jump in curvature (C1 kinds) shows as a step in the
// envelope. Curvature is that of the curve as drawn, seen from above (x and y): signed, positive
// where it turns left; needles point away from the centre of curvature.

#include "engine/piecewise_curve.h"

#include <QPainterPath>
#include <QPointF>

#include <vector>

namespace curves::view {

struct CombNeedle {
    QPointF base;    // scene coordinates
    QPointF normal;  // unit, scene coordinates
    double curvature = 0.0;
    [[nodiscard]] QPointF tip(double scale) const { return base - normal * (curvature * scale); }
};

struct CombRun {
    std::vector<CombNeedle> needles;
    std::vector<CombNeedle> lead;  // the previous segment's end: where the envelope comes from
    double maxCurvature = 0.0;     // largest |curvature| of the needles
};

inline constexpr double combSpacingPixels = 6.0;
inline constexpr int maxNeedlesPerSegment = 256;  // beyond ~1500 pixels a segment the needles spread apart

// Needles for segments [first, first + count) of `curve`, at `pixel` scene units per pixel.
[[nodiscard]] CombRun sampleComb(const engine::PiecewiseCurve& curve, int first, int count, double pixel);

// The needles and the envelope as one path, at `scale` (needle length per unit curvature).
[[nodiscard]] QPainterPath combPath(const CombRun& run, double scale);

}  // namespace curves::view
