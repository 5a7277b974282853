#pragma once
// What the window says about a curve that is not drawn: a curve still being placed (fewer
// points than its kind needs) is not an error, it gets a hint of what to do next; a curve whose
// points break a rule (x not increasing, duplicate points for chordal knots) gets the engine's
// message, shown in red.

#include "model/document.h"

namespace curves::model {

struct CurveStatus {
    enum class Kind { Drawn, Incomplete, Invalid } kind = Kind::Drawn;
    QString text;  // empty when drawn
};

[[nodiscard]] CurveStatus curveStatus(const Document& document, CurveId id);

}  // namespace curves::model
