#include "engine/piece_source.h"

#include "engine/global_spline.h"
#include "engine/local_spline.h"
#include "engine/piecewise_curve.h"
#include "engine/validate.h"

#include <algorithm>

namespace curves::engine {

PieceSourceResult PieceSource::make(const CurveSpec& spec)
{
    PieceSource source;
    source.m_spec = &spec;
    switch (spec.kind) {
    case CurveKind::Polynomial:  // small (a few dozen points at most): held whole
    case CurveKind::Hobby: {     // its angles need the whole solve: held whole as well
        BuildResult built = PiecewiseCurve::build(spec);
        if (auto* e = std::get_if<SpecError>(&built))
            return std::move(*e);
        auto& curve = std::get<PiecewiseCurve>(built);
        source.m_exact = curve.isExact();
        source.m_approximationError = curve.approximationError();
        source.m_pieces = std::move(curve).releaseBezier();
        source.m_count = source.m_pieces.size();
        return source;
    }
    case CurveKind::Natural:
    case CurveKind::Function:
        // as PiecewiseCurve::build(): the solve checks the points, validate() says what it found
        if (auto error = validateShape(spec))
            return *error;
        source.m_tangents = globalSplineTangents(spec);
        if (source.m_tangents.empty()) {
            if (auto error = validate(spec))
                return *error;
            return overflowError();
        }
        break;
    default:
        if (auto error = validate(spec))
            return *error;
    }
    source.m_count = std::size_t(segmentCountFor(spec));
    bool finite = true;
    source.forEachBlock([&](std::span<const CubicBezier> block) {
        finite = finite && std::all_of(block.begin(), block.end(), [](const CubicBezier& z) { return z.allFinite(); });
    });
    if (!finite)
        return overflowError();
    return source;
}

void PieceSource::piecesInto(std::size_t first, std::size_t count, std::vector<CubicBezier>& out) const
{
    out.resize(count);
    if (!m_pieces.empty()) {
        std::copy_n(m_pieces.begin() + std::ptrdiff_t(first), count, out.begin());
        return;
    }
    for (std::size_t k = 0; k < count; ++k)
        out[k] = m_tangents.empty() ? localSegment(*m_spec, int(first + k)) : globalSplineSegment(*m_spec, m_tangents, first + k);
}

}  // namespace curves::engine
