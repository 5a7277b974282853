#include "model/editor.h"

#include "model/commands/add_curve_command.h"
#include "model/commands/move_curve_command.h"
#include "model/commands/remove_curve_command.h"
#include "model/commands/set_attribute_command.h"
#include "model/commands/set_document_properties_command.h"
#include "model/kind_names.h"
#include "model/macro_guard.h"

#include <QCoreApplication>

#include <algorithm>

namespace curves::model {

namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("Editor", text);
}
}  // namespace

const CurveData* Editor::editable(CurveId id) const
{
    const CurveData* c = m_document.curve(id);
    return c && !c->locked ? c : nullptr;
}

QString Editor::curveName(CurveId id) const
{
    const CurveData* c = m_document.curve(id);
    return c ? c->name : QString();
}

bool Editor::nameTaken(const QString& name) const
{
    const auto& curves = m_document.project().curves;
    return std::any_of(curves.begin(), curves.end(), [&name](const CurveData& c) { return c.name == name; });
}

QString Editor::nextCurveName() const
{
    for (int n = m_document.curveCount() + 1;; ++n)
        if (const QString name = tr("Curve %1").arg(n); !nameTaken(name))
            return name;
}

QString Editor::copyName(const QString& name) const
{
    const QString base = tr("%1 copy").arg(name);
    if (!nameTaken(base))
        return base;
    for (int n = 2;; ++n)
        if (const QString numbered = tr("%1 copy %2").arg(name).arg(n); !nameTaken(numbered))
            return numbered;
}

CurveId Editor::addCurve(engine::CurveKind kind, std::vector<engine::Vec3> points, int row)
{
    CurveData curve;
    curve.name = nextCurveName();
    curve.spec.kind = kind;
    curve.spec.parameterization = kind == engine::CurveKind::CatmullRom ? engine::Parameterization::Centripetal
                                                                        : engine::Parameterization::Uniform;
    curve.spec.points = std::move(points);
    if (kind == engine::CurveKind::Hermite)
        curve.spec.tangents.assign(curve.spec.points.size(), engine::Vec3(1, 0, 0));
    curve.style.color = paletteColor(m_document.curveCount());
    return addCurve(std::move(curve), row);
}

CurveId Editor::addCurve(CurveData curve, int row)
{
    if (curve.name.isEmpty())
        curve.name = nextCurveName();
    const QString text = tr("Add %1").arg(curve.name);
    auto* command = new AddCurveCommand(m_document, std::move(curve), row < 0 ? m_document.curveCount() : row, text);
    const CurveId id = command->curveId();
    m_document.undoStack().push(command);
    return id;
}

std::vector<CurveId> Editor::addCurves(std::vector<CurveData> curves, const QString& text)
{
    std::vector<CurveId> ids;
    if (curves.empty())
        return ids;
    const MacroGuard step(m_document.undoStack(), text);
    for (CurveData& c : curves) {
        if (c.style.color == CurveStyle{}.color)
            c.style.color = paletteColor(m_document.curveCount());
        ids.push_back(addCurve(std::move(c), -1));  // each named after the ones before it
    }
    return ids;
}

void Editor::removeCurves(const std::vector<CurveId>& ids)
{
    std::vector<CurveId> present;
    for (CurveId id : ids)
        if (m_document.curve(id))
            present.push_back(id);
    if (present.empty())
        return;
    const QString text = present.size() == 1 ? tr("Delete %1").arg(curveName(present.front()))
                                             : tr("Delete %1 curves").arg(present.size());
    auto* parent = new QUndoCommand(text);
    for (CurveId id : present)
        new RemoveCurveCommand(m_document, id, text, parent);
    m_document.undoStack().push(parent);
}

bool Editor::renameCurve(CurveId id, const QString& name)
{
    const QString trimmed = name.trimmed();
    if (!m_document.curve(id) || trimmed.isEmpty() || trimmed == curveName(id))
        return false;
    m_document.undoStack().push(new SetAttributeCommand<QString>(m_document, id, attribute::name, &Document::setName,
                                                                 trimmed, tr("Rename %1 to %2").arg(curveName(id), trimmed)));
    return true;
}

bool Editor::moveCurve(CurveId id, int toRow)
{
    const int from = m_document.rowOf(id);
    if (from < 0 || toRow < 0 || toRow >= m_document.curveCount() || toRow == from)
        return false;
    const QString text = toRow < from ? tr("Move %1 up").arg(curveName(id)) : tr("Move %1 down").arg(curveName(id));
    m_document.undoStack().push(new MoveCurveCommand(m_document, id, toRow, text));
    return true;
}

bool Editor::setStyle(CurveId id, const CurveStyle& style)
{
    const CurveData* c = editable(id);
    if (!c || c->style == style)
        return false;
    const QString text = c->style.color != style.color ? tr("Set color of %1").arg(c->name)
                                                       : tr("Set width of %1 to %2").arg(c->name).arg(style.width);
    m_document.undoStack().push(
        new SetAttributeCommand<CurveStyle>(m_document, id, attribute::style, &Document::setStyle, style, text));
    return true;
}

bool Editor::setVisible(CurveId id, bool visible)
{
    const CurveData* c = m_document.curve(id);
    if (!c || c->visible == visible)
        return false;
    const QString text = visible ? tr("Show %1").arg(c->name) : tr("Hide %1").arg(c->name);
    m_document.undoStack().push(
        new SetAttributeCommand<bool>(m_document, id, attribute::visible, &Document::setVisible, visible, text));
    return true;
}

bool Editor::setLocked(CurveId id, bool locked)
{
    const CurveData* c = m_document.curve(id);
    if (!c || c->locked == locked)
        return false;
    const QString text = locked ? tr("Lock %1").arg(c->name) : tr("Unlock %1").arg(c->name);
    m_document.undoStack().push(
        new SetAttributeCommand<bool>(m_document, id, attribute::locked, &Document::setLocked, locked, text));
    return true;
}

bool Editor::setDocumentProperties(Units units, const QString& title)
{
    const Project& p = m_document.project();
    if (p.units == units && p.title == title)
        return false;
    const QString text = p.units != units ? tr("Set units to %1").arg(unitsName(units)) : tr("Set title");
    m_document.undoStack().push(new SetDocumentPropertiesCommand(m_document, units, title, text));
    return true;
}

}  // namespace curves::model
