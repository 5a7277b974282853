#include "model/kind_names.h"

#include <QCoreApplication>

namespace curves::model {

QString kindDisplayName(engine::CurveKind kind)
{
    using engine::CurveKind;
    switch (kind) {
    case CurveKind::Polynomial: return QCoreApplication::translate("Curves", "Polynomial");
    case CurveKind::Function: return QCoreApplication::translate("Curves", "Function spline");
    case CurveKind::Natural: return QCoreApplication::translate("Curves", "Natural spline");
    case CurveKind::Hermite: return QCoreApplication::translate("Curves", "Hermite");
    case CurveKind::CatmullRom: return QCoreApplication::translate("Curves", "Catmull-Rom");
    case CurveKind::Cardinal: return QCoreApplication::translate("Curves", "Cardinal");
    case CurveKind::Bezier: return QCoreApplication::translate("Curves", "Bézier");
    case CurveKind::BSpline: return QCoreApplication::translate("Curves", "B-spline");
    case CurveKind::Hobby: return QCoreApplication::translate("Curves", "Hobby");
    }
    return {};
}

QString parameterizationDisplayName(engine::Parameterization p)
{
    using engine::Parameterization;
    switch (p) {
    case Parameterization::Uniform: return QCoreApplication::translate("Curves", "Uniform");
    case Parameterization::Chordal: return QCoreApplication::translate("Curves", "Chordal");
    case Parameterization::Centripetal: return QCoreApplication::translate("Curves", "Centripetal");
    }
    return {};
}

}  // namespace curves::model
