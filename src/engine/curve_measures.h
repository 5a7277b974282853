#pragma once
// Arc length, tight bounds and the largest curvature and torsion of a solved curve, kept per segment so that after a local edit
// only the re-solved segments are measured again: O(changed) integrals plus an O(n) sum of
// cached numbers (about a millisecond at 10^6 segments). Accuracy as arcLength() and
// boundingBox() (analysis.h): the totals are those functions' results up to summation order.

#include "engine/analysis.h"

#include <vector>

namespace curves::engine {

class CurveMeasures {
public:
    void measure(const PiecewiseCurve& curve);  // every segment
    // Segments `changed` of `curve` were re-solved (wrapping on closed curves); a curve with
    // another segment count is measured anew.
    void update(const PiecewiseCurve& curve, SegmentRange changed);
    void clear();

    [[nodiscard]] int segmentCount() const noexcept { return static_cast<int>(m_lengths.size()); }
    [[nodiscard]] double length() const noexcept { return m_length; }
    [[nodiscard]] const Box& box() const noexcept { return m_box; }
    // curvatureExtremes() of the whole curve, at extremeSamples parameters a segment, the largest
    // curvature then refined in the refinedSegments segments whose samples show the most: sampled
    // densely (maxExtremeSamples) and its peak found by curvaturePeak(), so it is the true maximum
    // to rounding, as the Curvature panel's, unless a far narrower peak hides elsewhere
    [[nodiscard]] const CurvatureExtremes& extremes() const noexcept { return m_extremes; }
    static constexpr int extremeSamples = 17;
    static constexpr std::size_t refinedSegments = 8;

private:
    void measureSegment(const PiecewiseCurve& curve, int segment);
    void total(const PiecewiseCurve& curve);

    std::vector<double> m_lengths;
    std::vector<Box> m_boxes;
    std::vector<CurvatureExtremes> m_segmentExtremes;
    double m_length = 0.0;
    Box m_box;
    CurvatureExtremes m_extremes;
};

}  // namespace curves::engine
