#pragma once
// Checks a spec against the contract of its kind (docs/engine.md, "Validation"). Every build goes
// through it, so nothing downstream sees too few points, NaN, or a zero-length chordal knot.

#include "engine/curve_spec.h"
#include "engine/spec_error.h"

#include <optional>

namespace curves::engine {

// The first problem found, or nothing. Cost O(n).
[[nodiscard]] std::optional<SpecError> validate(const CurveSpec& spec);

// The checks that do not look at individual points or tangents (kind, closed, dimension, point
// and tangent counts, tension, end conditions): O(1). validate() = these + the per-point checks.
[[nodiscard]] std::optional<SpecError> validateShape(const CurveSpec& spec);

// The checks that depend on points [first, last] only (finite coordinates, a 2-D z of 0,
// distinct chordal neighbours, increasing x): enough after a move of those points in an
// otherwise valid spec. Indices wrap for closed curves.
[[nodiscard]] std::optional<SpecError> validatePoints(const CurveSpec& spec, int first, int last);

}  // namespace curves::engine
