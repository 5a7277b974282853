#include "model/curve_status.h"

#include <QCoreApplication>

namespace curves::model {

CurveStatus curveStatus(const Document& document, CurveId id)
{
    const CurveData* c = document.curve(id);
    const engine::SpecError* problem = c ? document.problem(id) : nullptr;
    if (!problem)
        return {};
    const engine::CurveSpec& spec = c->spec;
    const int n = static_cast<int>(spec.points.size());
    const int least = engine::minimumPoints(spec.kind, spec.closed);
    if (n < least) {
        const QString text = n == 0 ? QCoreApplication::translate("CurveStatus", "Click on the canvas to place points: this curve needs at least %1.").arg(least)
                                    : QCoreApplication::translate("CurveStatus", "Click to place more points: this curve needs at least %1, it has %2.")
                                          .arg(least).arg(n);
        return {CurveStatus::Kind::Incomplete, text};
    }
    return {CurveStatus::Kind::Invalid, QString::fromStdString(problem->describe())};
}

}  // namespace curves::model
