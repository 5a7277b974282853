#include "engine/curve_spec.h"

namespace curves::engine {

int segmentCountFor(const CurveSpec& spec) noexcept
{
    const int n = static_cast<int>(spec.points.size());
    if (n < minimumPoints(spec.kind, spec.closed))
        return 0;
    switch (spec.kind) {
    case CurveKind::Bezier: return spec.closed ? n / 3 : (n - 1) / 3;
    case CurveKind::BSpline: return spec.closed ? n : n - 3;
    default: return spec.closed ? n : n - 1;
    }
}

}  // namespace curves::engine
