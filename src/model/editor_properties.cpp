// Editor: curve options and whole-curve operations (conversion, closing, reversal).

#include "model/editor.h"

#include "engine/conversion.h"
#include "engine/hobby.h"
#include "model/commands/set_properties_command.h"
#include "model/commands/set_spec_command.h"
#include "model/kind_names.h"

#include <QCoreApplication>

namespace curves::model {

namespace {

using engine::CurveKind;
using engine::Vec3;

QString tr(const char* text)
{
    return QCoreApplication::translate("Editor", text);
}

// What a conversion changed besides the kind, for the History panel: " (opened, 4 → 10 points)".
QString conversionDetails(const engine::CurveSpec& from, const engine::CurveSpec& to)
{
    QStringList changes;
    if (from.closed && !to.closed)
        changes << tr("opened");
    if (from.dimension == 3 && to.dimension == 2)
        changes << tr("flattened to 2-D");
    if (from.points.size() != to.points.size())
        changes << tr("%1 → %2 points").arg(from.points.size()).arg(to.points.size());
    if (from.tangents.empty() && !to.tangents.empty())
        changes << tr("tangents from the curve");
    return changes.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(changes.join(QStringLiteral(", ")));
}

}  // namespace

bool Editor::convertKind(CurveId id, CurveKind kind)
{
    const CurveData* c = editable(id);
    if (!c || c->spec.kind == kind)
        return false;
    const engine::PiecewiseCurve* curve = m_document.solved(id);
    // only what the target kind requires changes: knots, tension and end conditions stay
    engine::CurveSpec spec = engine::convertedSpec(c->spec, curve ? *curve : engine::PiecewiseCurve(), kind);
    if (engine::isGraphKind(kind))
        spec.dimension = 2;
    const QString text = tr("Convert %1 to %2").arg(c->name, kindDisplayName(kind)) + conversionDetails(c->spec, spec);
    m_document.undoStack().push(new SetSpecCommand(m_document, id, std::move(spec), text));
    return true;
}

bool Editor::setClosed(CurveId id, bool closed)
{
    const CurveData* c = editable(id);
    if (!c || c->spec.closed == closed || (closed && engine::isGraphKind(c->spec.kind)))
        return false;
    const QString text = closed ? tr("Close %1").arg(c->name) : tr("Open %1").arg(c->name);
    if (c->spec.kind == CurveKind::Bezier && !c->spec.points.empty()) {
        // keep 3k+1 <-> 3k: closing adds a straight closing segment, opening repeats the first anchor
        engine::CurveSpec spec = c->spec;
        spec.closed = closed;
        if (closed) {
            const Vec3 from = spec.points.back(), to = spec.points.front();
            if (spec.points.size() % 3 == 1) {
                spec.points.push_back(from + (to - from) / 3.0);
                spec.points.push_back(from + 2.0 * (to - from) / 3.0);
            }
        } else if (spec.points.size() % 3 == 0) {
            spec.points.push_back(spec.points.front());
        }
        m_document.undoStack().push(new SetSpecCommand(m_document, id, std::move(spec), text));
        return true;
    }
    CurveProperties p = propertiesOf(c->spec);
    p.closed = closed;
    m_document.undoStack().push(new SetPropertiesCommand(m_document, id, p, 0, text));
    return true;
}

bool Editor::setParameterization(CurveId id, engine::Parameterization param)
{
    const CurveData* c = editable(id);
    if (!c || c->spec.parameterization == param)
        return false;
    CurveProperties p = propertiesOf(c->spec);
    p.parameterization = param;
    const QString text = tr("Set parameterization to %1").arg(parameterizationDisplayName(param).toLower());
    m_document.undoStack().push(new SetPropertiesCommand(m_document, id, p, 0, text));
    return true;
}

bool Editor::setTension(CurveId id, double tension, quint64 gesture)
{
    const CurveData* c = editable(id);
    if (!c || !(tension >= -1.0 && tension <= 1.0))
        return false;
    CurveProperties p = propertiesOf(c->spec);
    if (p.tension == tension)
        return false;
    p.tension = canonical(tension);
    const QString text = tr("Set tension to %1").arg(tension, 0, 'f', 2);
    m_document.undoStack().push(new SetPropertiesCommand(m_document, id, p, gesture, text));
    return true;
}

bool Editor::setGivenDirection(CurveId id, int index, const Vec3& direction)
{
    const CurveData* c = editable(id);
    if (!c || !engine::takesGivenDirections(c->spec.kind) || index < 0 || index >= int(c->spec.points.size()) || !direction.allFinite())
        return false;
    engine::CurveSpec spec = c->spec;
    spec.tangents.resize(spec.points.size(), Vec3::Zero());
    const Vec3 planar(direction.x(), direction.y(), 0.0);
    if (spec.tangents[std::size_t(index)] == planar)
        return false;
    spec.tangents[std::size_t(index)] = planar;
    if (std::all_of(spec.tangents.begin(), spec.tangents.end(), [](const Vec3& d) { return d.isZero(); }))
        spec.tangents.clear();  // every point free: no list, as the file keeps it
    const QString text = planar.isZero() ? tr("Free the direction at point %1").arg(index) : tr("Fix the direction at point %1").arg(index);
    m_document.undoStack().push(new SetSpecCommand(m_document, id, std::move(spec), text));
    return true;
}

bool Editor::setPointTensions(CurveId id, const std::vector<int>& points, double tension, quint64 gesture)
{
    const CurveData* c = editable(id);
    if (!c || c->spec.kind != CurveKind::Hobby || !(tension >= engine::minimumHobbyTension && tension <= engine::maximumHobbyTension))
        return false;
    const std::size_t n = c->spec.points.size();
    CurveProperties p = propertiesOf(c->spec);
    if (p.tensions.size() != n)
        p.tensions.assign(n, engine::defaultHobbyTension);
    int changed = 0;
    for (std::size_t k = 0; k < n; ++k)
        if (points.empty() || std::binary_search(points.begin(), points.end(), int(k))) {
            p.tensions[k] = canonical(tension);
            ++changed;
        }
    if (std::all_of(p.tensions.begin(), p.tensions.end(), [](double t) { return t == engine::defaultHobbyTension; }))
        p.tensions.clear();  // all at the default: no list, as the file keeps it
    if (changed == 0 || p == propertiesOf(c->spec))
        return false;
    const QString value = QString::number(tension, 'f', 2);
    const QString text = points.empty() ? tr("Set tension of %1 to %2").arg(c->name, value)
                         : points.size() == 1 ? tr("Set tension of point %1 to %2").arg(points.front()).arg(value)
                                              : tr("Set tension of %1 points to %2").arg(changed).arg(value);
    m_document.undoStack().push(new SetPropertiesCommand(m_document, id, p, gesture, text));
    return true;
}

bool Editor::setEndCondition(CurveId id, bool atEnd, const engine::EndCondition& condition)
{
    const CurveData* c = editable(id);
    if (!c)
        return false;
    CurveProperties p = propertiesOf(c->spec);
    engine::EndCondition& target = atEnd ? p.end : p.start;
    if (target == condition)
        return false;
    target = condition;
    target.derivative = canonical(condition.derivative);
    target.slope = canonical(condition.slope);
    target.curl = canonical(condition.curl);
    const QString which = atEnd ? tr("end") : tr("start");
    const QString text = engine::usesCurls(c->spec.kind) ? tr("Set curl at the %1 of %2 to %3").arg(which, c->name).arg(condition.curl, 0, 'g', 4)
                         : condition.type == engine::EndCondition::Type::Clamped ? tr("Clamp %1 of %2").arg(which, c->name)
                                                                                 : tr("Make %1 of %2 natural").arg(which, c->name);
    m_document.undoStack().push(new SetPropertiesCommand(m_document, id, p, 0, text));
    return true;
}

bool Editor::setDimension(CurveId id, int dimension)
{
    const CurveData* c = editable(id);
    if (!c || c->spec.dimension == dimension || (dimension != 2 && dimension != 3) ||
        (dimension == 3 && engine::isGraphKind(c->spec.kind)))
        return false;
    engine::CurveSpec spec = c->spec;
    spec.dimension = dimension;
    if (dimension == 2) {  // flatten onto the plane z = 0
        for (Vec3& p : spec.points)
            p.z() = 0.0;
        for (Vec3& m : spec.tangents)
            m.z() = 0.0;
        spec.start.derivative.z() = 0.0;
        spec.end.derivative.z() = 0.0;
    }
    const QString text = dimension == 3 ? tr("Make %1 3-D").arg(c->name) : tr("Flatten %1 to 2-D").arg(c->name);
    m_document.undoStack().push(new SetSpecCommand(m_document, id, std::move(spec), text));
    return true;
}

bool Editor::reverse(CurveId id)
{
    const CurveData* c = editable(id);
    if (!c)
        return false;
    std::optional<engine::CurveSpec> spec = engine::reversedSpec(c->spec);
    if (!spec)
        return false;
    m_document.undoStack().push(new SetSpecCommand(m_document, id, std::move(*spec), tr("Reverse %1").arg(c->name)));
    return true;
}

}  // namespace curves::model
