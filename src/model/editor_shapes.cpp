// Editor: edits of whole curves as shapes: transforms, split, join, duplicate.

#include "model/editor.h"

#include "engine/conversion.h"
#include "model/commands/add_curve_command.h"
#include "model/commands/move_points_command.h"
#include "model/commands/remove_curve_command.h"
#include "model/commands/set_spec_command.h"
#include "model/macro_guard.h"

#include <QCoreApplication>

#include <algorithm>

namespace curves::model {

namespace {

using engine::CurveKind;
using engine::MapFit;
using engine::Vec3;

QString tr(const char* text)
{
    return QCoreApplication::translate("Editor", text);
}

// A Bézier anchor carries its handles: the points a transform of `indices` really moves.
std::vector<int> withBezierHandles(const engine::CurveSpec& spec, std::vector<int> indices)
{
    if (spec.kind != CurveKind::Bezier)
        return indices;
    const int n = static_cast<int>(spec.points.size());
    std::vector<int> out;
    for (int i : indices) {
        out.push_back(i);
        if (i % 3 != 0)
            continue;
        for (int handle : {i - 1, i + 1})
            if (spec.closed || (handle >= 0 && handle < n))
                out.push_back((handle + n) % n);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace

Editor::TransformOutcome Editor::transformCurves(const std::vector<CurveId>& ids, const engine::AffineMap& map,
                                                 const QString& text, WhenReshaped reshaped)
{
    TransformOutcome outcome;
    std::vector<CurveId> targets;
    for (CurveId id : ids) {
        const CurveData* c = editable(id);
        if (!c) {
            outcome.skipped += m_document.curve(id) ? 1 : 0;
            continue;
        }
        const MapFit fit = engine::mapFit(c->spec, map);
        if (fit == MapFit::Breaks && reshaped != WhenReshaped::ConvertToBezier) {
            ++outcome.skipped;
            continue;
        }
        targets.push_back(id);
    }
    if (targets.empty())
        return outcome;
    const MacroGuard macro(m_document.undoStack(), text);
    for (CurveId id : targets) {
        const CurveData* c = m_document.curve(id);
        if (engine::mapFit(c->spec, map) != MapFit::Exact && reshaped == WhenReshaped::ConvertToBezier &&
            convertKind(id, CurveKind::Bezier)) {
            ++outcome.converted;
            c = m_document.curve(id);
        }
        m_document.undoStack().push(new SetSpecCommand(m_document, id, engine::mappedSpec(c->spec, map), text));
        ++outcome.transformed;
    }
    return outcome;
}

bool Editor::transformPoints(CurveId id, std::vector<int> indices, const engine::AffineMap& input, const QString& text)
{
    const CurveData* c = editable(id);
    if (!c || indices.empty())
        return false;
    const int n = static_cast<int>(c->spec.points.size());
    if (std::any_of(indices.begin(), indices.end(), [n](int i) { return i < 0 || i >= n; }))
        return false;
    // a plane curve's points stay in its plane; graphs keep their own rules through validation
    const engine::AffineMap map = c->spec.dimension == 2 ? engine::planePart(input) : input;
    indices = withBezierHandles(c->spec, std::move(indices));
    std::vector<Vec3> to;
    for (int i : indices)
        to.push_back(map(c->spec.points[std::size_t(i)]));
    const bool turnsTangents = !c->spec.tangents.empty() && !map.linear.isIdentity();
    const MacroGuard macro(m_document.undoStack(), text);
    if (turnsTangents) {
        std::vector<Vec3> tangents;
        for (int i : indices)
            tangents.push_back(map.linear * c->spec.tangents[std::size_t(i)]);
        m_document.undoStack().push(
            new MovePointsCommand(m_document, id, MovePointsCommand::Target::Tangents, indices, std::move(tangents), text));
    }
    m_document.undoStack().push(
        new MovePointsCommand(m_document, id, MovePointsCommand::Target::Points, std::move(indices), std::move(to), text));
    return true;
}

QString Editor::partName(const QString& name, int part) const
{
    for (;; ++part)
        if (const QString candidate = tr("%1 part %2").arg(name).arg(part); !nameTaken(candidate))
            return candidate;
}

std::optional<Editor::SplitOutcome> Editor::applySplit(CurveId id, engine::SplitResult split)
{
    const CurveData* c = m_document.curve(id);
    if (!c || split.parts.empty())
        return std::nullopt;
    const QString text = split.parts.size() == 1 ? tr("Open %1 at the cut").arg(c->name) : tr("Split %1").arg(c->name);
    const CurveData original = *c;
    const MacroGuard macro(m_document.undoStack(), text);
    SplitOutcome outcome{{id}, split.fidelity};
    m_document.undoStack().push(new SetSpecCommand(m_document, id, std::move(split.parts.front()), text));
    int row = m_document.rowOf(id);
    for (std::size_t i = 1; i < split.parts.size(); ++i) {
        CurveData next = original;
        next.id = {};
        next.name = partName(original.name, int(i) + 1);
        next.spec = std::move(split.parts[i]);
        auto* add = new AddCurveCommand(m_document, std::move(next), ++row, text);
        outcome.parts.push_back(add->curveId());
        m_document.undoStack().push(add);
    }
    return outcome;
}

std::optional<Editor::SplitOutcome> Editor::splitAtPoint(CurveId id, int index)
{
    const CurveData* c = editable(id);
    const engine::PiecewiseCurve* curve = m_document.solved(id);
    if (!c || !curve)
        return std::nullopt;
    auto split = engine::splitAtPoint(c->spec, *curve, index);
    return split ? applySplit(id, std::move(*split)) : std::nullopt;
}

std::optional<Editor::SplitOutcome> Editor::splitAtPlace(CurveId id, int segment, double t)
{
    const CurveData* c = editable(id);
    const engine::PiecewiseCurve* curve = m_document.solved(id);
    if (!c || !curve)
        return std::nullopt;
    auto split = engine::splitAtPlace(c->spec, *curve, segment, t);
    return split ? applySplit(id, std::move(*split)) : std::nullopt;
}

bool Editor::joinCurves(CurveId firstId, CurveId secondId, QString* why)
{
    const auto fail = [why](const QString& reason) {
        if (why)
            *why = reason;
        return false;
    };
    const CurveData* first = editable(firstId);
    const CurveData* second = editable(secondId);
    if (!first || !second || firstId == secondId)
        return fail(tr("two unlocked curves are needed"));
    engine::CurveSpec a = first->spec, b = second->spec;
    if (a.points.empty() || b.points.empty())
        return fail(tr("a curve without points has no end"));
    if (engine::isGraphKind(a.kind)) {
        if (a.points.front().x() > b.points.front().x())
            std::swap(a, b);  // graphs join in x order, never reversed
    } else {
        // the nearest pair of ends meets: reverse one or both so it is a's end and b's start
        const double d[4] = {(a.points.back() - b.points.front()).norm(), (a.points.back() - b.points.back()).norm(),
                             (a.points.front() - b.points.front()).norm(), (a.points.front() - b.points.back()).norm()};
        const int best = int(std::min_element(std::begin(d), std::end(d)) - std::begin(d));
        if ((best == 2 || best == 3) && !a.closed)
            a = engine::reversedSpec(a).value_or(a);
        if ((best == 1 || best == 3) && !b.closed)
            b = engine::reversedSpec(b).value_or(b);
    }
    std::string reason;
    std::optional<engine::CurveSpec> spec = engine::joined(a, b, &reason);
    if (!spec)
        return fail(QString::fromStdString(reason));
    const engine::BuildResult built = engine::PiecewiseCurve::build(*spec);
    if (const auto* error = std::get_if<engine::SpecError>(&built))
        return fail(QString::fromStdString(error->describe()));
    const QString text = tr("Join %1 and %2").arg(first->name, second->name);
    const MacroGuard macro(m_document.undoStack(), text);
    m_document.undoStack().push(new SetSpecCommand(m_document, firstId, std::move(*spec), text));
    m_document.undoStack().push(new RemoveCurveCommand(m_document, secondId, text));
    return true;
}

std::vector<CurveId> Editor::duplicateCurves(const std::vector<CurveId>& ids, const Vec3& offset)
{
    std::vector<CurveData> copies;
    for (CurveId id : ids)
        if (const CurveData* c = m_document.curve(id))
            copies.push_back(*c);
    if (copies.empty())
        return {};
    const QString text = copies.size() == 1 ? tr("Duplicate %1").arg(copies.front().name) : tr("Duplicate %1 curves").arg(copies.size());
    const MacroGuard macro(m_document.undoStack(), text);
    std::vector<CurveId> made;
    for (CurveData& c : copies) {
        const int row = m_document.rowOf(c.id);
        c.id = {};
        c.name = copyName(c.name);
        c.locked = false;
        c.spec = engine::translatedSpec(std::move(c.spec), offset);
        made.push_back(addCurve(std::move(c), row + 1));  // right after its original
    }
    return made;
}

bool Editor::replaceByFit(CurveId id, engine::CurveSpec fitted, const QString& text)
{
    const CurveData* c = editable(id);
    if (!c || fitted.points.empty())
        return false;
    m_document.undoStack().push(new SetSpecCommand(m_document, id, std::move(fitted), text));
    return true;
}

}  // namespace curves::model
