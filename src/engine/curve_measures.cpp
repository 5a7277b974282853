#include "engine/curve_measures.h"

#include <algorithm>

namespace curves::engine {

void CurveMeasures::measure(const PiecewiseCurve& curve)
{
    const auto n = static_cast<std::size_t>(curve.segmentCount());
    m_lengths.assign(n, 0.0);
    m_boxes.assign(n, Box{});
    m_segmentExtremes.assign(n, CurvatureExtremes{});
    for (int s = 0; s < curve.segmentCount(); ++s)
        measureSegment(curve, s);
    total(curve);
}

void CurveMeasures::update(const PiecewiseCurve& curve, SegmentRange changed)
{
    const int n = curve.segmentCount();
    if (n != segmentCount() || changed.count >= n) {
        measure(curve);
        return;
    }
    for (int k = 0; k < changed.count; ++k)
        measureSegment(curve, (changed.first + k) % n);
    total(curve);
}

void CurveMeasures::clear()
{
    m_lengths.clear();
    m_boxes.clear();
    m_segmentExtremes.clear();
    m_length = 0.0;
    m_box = Box{};
    m_extremes = CurvatureExtremes{};
}

void CurveMeasures::measureSegment(const PiecewiseCurve& curve, int segment)
{
    const auto s = static_cast<std::size_t>(segment);
    m_lengths[s] = arcLength(curve, segment);
    m_boxes[s] = boundingBox(curve.segmentPieces(segment));
    m_segmentExtremes[s] = curvatureExtremes(curve, segment, extremeSamples);
}

void CurveMeasures::total(const PiecewiseCurve& curve)
{
    m_length = 0.0;
    for (double l : m_lengths)
        m_length += l;
    m_box = Box{};
    for (const Box& b : m_boxes)
        m_box.include(b);
    m_extremes = CurvatureExtremes{};
    for (const CurvatureExtremes& e : m_segmentExtremes) {
        m_extremes.maxCurvature = std::max(m_extremes.maxCurvature, e.maxCurvature);
        m_extremes.maxTorsion = std::max(m_extremes.maxTorsion, e.maxTorsion);
    }
    // the samples miss a sharp peak between them, by more than 10 % where a curve nearly cusps:
    // the few segments whose samples come nearest the greatest are scanned densely and their
    // peak found exactly (an edit of a long curve stays O(n))
    std::vector<std::size_t> near;
    for (std::size_t s = 0; s < m_segmentExtremes.size(); ++s)
        if (m_segmentExtremes[s].maxCurvature > 0.0)
            near.push_back(s);
    const auto larger = [this](std::size_t a, std::size_t b) {
        return m_segmentExtremes[a].maxCurvature > m_segmentExtremes[b].maxCurvature;
    };
    if (near.size() > refinedSegments) {
        std::nth_element(near.begin(), near.begin() + refinedSegments, near.end(), larger);
        near.resize(refinedSegments);
    }
    const double spacing = 1.0 / (maxExtremeSamples - 1);
    for (std::size_t s : near) {
        const int segment = static_cast<int>(s);
        const double at = curvatureExtremes(curve, segment, maxExtremeSamples).maxCurvatureAt;
        const double t = curvaturePeak(curve, segment, at - spacing, at + spacing);
        m_extremes.maxCurvature = std::max(m_extremes.maxCurvature, std::abs(curvature(curve, segment, t)));
    }
}

}  // namespace curves::engine
