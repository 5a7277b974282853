#pragma once
// The curvature comb of a run of segments as the canvas draws it: needles along the normal, of
// length curvature x scale, spaced evenly on screen (about `spacingPixels` apart at the current
// zoom, however long or short the segments are), and the envelope joining their tips. At each
// joint both sides are sampled, so a jump in curvature (C1 kinds) shows as a step in the
// envelope. Curvature is the true (space) curvature |P' x P''| / |P'|³, along the principal
// normal, as the view sees it: the needles point away from the centre of curvature, and shorten
// where the normal leaves the view plane. For a plane curve in its own plane this is the signed
// curvature along the left normal.

#include "engine/piecewise_curve.h"
#include "view/scene_coordinates.h"

#include <QPainterPath>
#include <QPointF>

#include <vector>

namespace curves::view {

struct CombNeedle {
    QPointF base;    // scene coordinates
    QPointF normal;  // the principal normal as seen (unit when it lies in the view plane)
    double curvature = 0.0;  // |kappa|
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
[[nodiscard]] CombRun sampleComb(const engine::PiecewiseCurve& curve, int first, int count, double pixel,
                                 const Projection& view = topView);

// The needles and the envelope as one path, at `scale` (needle length per unit curvature).
[[nodiscard]] QPainterPath combPath(const CombRun& run, double scale);

}  // namespace curves::view
