#include "engine/curvature_profile.h"

#include "engine/analysis.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace curves::engine {

CurvatureProfile curvatureProfile(const PiecewiseCurve& curve, int maxSamples)
{
    CurvatureProfile p;
    const int segments = curve.segmentCount();
    if (segments == 0)
        return p;
    p.spatial = curve.dimension() == 3;
    const int perSegment = std::clamp(maxSamples / segments, 2, 64);
    p.samples.reserve(std::size_t(segments) * std::size_t(perSegment) + 1);
    double s = 0.0;
    for (int segment = 0; segment < segments; ++segment) {
        if (segment > 0)
            p.joints.push_back(s);
        double previous = 0.0;
        // each segment's samples include its start; the last segment's end closes the list
        const int count = segment == segments - 1 ? perSegment + 1 : perSegment;
        for (int k = 0; k < count; ++k) {
            const double t = double(k) / double(perSegment);
            if (k > 0)
                s += arcLength(curve, segment, previous, segment, t);
            previous = t;
            p.samples.push_back({segment, t, s, curvature(curve, segment, t), p.spatial ? torsion(curve, segment, t) : 0.0});
        }
        if (segment < segments - 1)
            s += arcLength(curve, segment, previous, segment, 1.0);
    }
    p.length = s;
    const auto byKappa = [](const ProfileSample& a, const ProfileSample& b) { return a.kappa < b.kappa; };
    p.minimum = int(std::min_element(p.samples.begin(), p.samples.end(), byKappa) - p.samples.begin());
    p.maximum = int(std::max_element(p.samples.begin(), p.samples.end(), byKappa) - p.samples.begin());
    // the extremes found exactly between their neighbours (a sample misses a peak by up to a few
    // per cent), so the read-out agrees with Properties' largest curvature: each a sample of its
    // own beside the one that found it, so the even samples and the joints stay as they are
    const double spacing = 1.0 / perSegment;
    for (const auto& [index, other, sign] : {std::tuple(&p.minimum, &p.maximum, -1), std::tuple(&p.maximum, &p.minimum, 1)}) {
        const ProfileSample found = p.samples[std::size_t(*index)];
        const double t = curvaturePeak(curve, found.segment, found.t - spacing, found.t + spacing, sign);
        const double kappa = curvature(curve, found.segment, t);
        if (!(sign * (kappa - found.kappa) > 1e-12 * std::abs(found.kappa)))
            continue;  // the sample was the extreme, to rounding
        const double moved = arcLength(curve, found.segment, found.t, found.segment, t);
        const ProfileSample peak{found.segment, t, found.s + (t < found.t ? -moved : moved), kappa,
                                 p.spatial ? torsion(curve, found.segment, t) : 0.0};
        const int at = t < found.t ? *index : *index + 1;
        p.samples.insert(p.samples.begin() + at, peak);
        if (*other >= at)
            ++*other;  // it moved on with the samples after the new one
        *index = at;
    }
    return p;
}

ProfilePlace placeAtLength(const CurvatureProfile& profile, double s)
{
    const auto& v = profile.samples;
    if (v.empty())
        return {};
    const auto after = std::lower_bound(v.begin(), v.end(), s, [](const ProfileSample& a, double x) { return a.s < x; });
    if (after == v.begin())
        return {v.front().segment, v.front().t};
    if (after == v.end())
        return {v.back().segment, v.back().t};
    const ProfileSample& b = *after;
    const ProfileSample& a = *(after - 1);
    const double f = b.s > a.s ? (s - a.s) / (b.s - a.s) : 0.0;
    if (a.segment != b.segment)  // b starts the next segment: a runs to the end of its own
        return f < 1.0 ? ProfilePlace{a.segment, a.t + f * (1.0 - a.t)} : ProfilePlace{b.segment, b.t};
    return {a.segment, a.t + f * (b.t - a.t)};
}

double lengthAtPlace(const CurvatureProfile& profile, int segment, double t)
{
    const auto& v = profile.samples;
    if (v.empty())
        return 0.0;
    const auto after = std::lower_bound(v.begin(), v.end(), std::pair(segment, t), [](const ProfileSample& a, const std::pair<int, double>& x) {
        return a.segment < x.first || (a.segment == x.first && a.t < x.second);
    });
    if (after == v.begin())
        return v.front().s;
    if (after == v.end())
        return v.back().s;
    if (after->segment == segment && after->t == t)
        return after->s;
    const ProfileSample& b = *after;
    const ProfileSample& a = *(after - 1);
    const double tB = b.segment == segment ? b.t : 1.0;
    const double tA = a.segment == segment ? a.t : 0.0;
    const double f = tB > tA ? (t - tA) / (tB - tA) : 0.0;
    return a.s + f * (b.s - a.s);
}

}  // namespace curves::engine
