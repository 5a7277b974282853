// Editor: point edits. Bézier curves keep their anchor, control, control, anchor structure: a new
// point arrives as an anchor with two controls, and deleting an anchor takes its two controls.

#include "model/editor.h"

#include "engine/bezier_nodes.h"
#include "engine/conversion.h"
#include "model/commands/insert_points_command.h"
#include "model/commands/move_points_command.h"
#include "model/commands/remove_points_command.h"
#include "model/commands/set_attribute_command.h"
#include "model/commands/set_spec_command.h"
#include "model/point_drag.h"
#include "model/macro_guard.h"

#include <QCoreApplication>

#include <algorithm>

namespace curves::model {

namespace {

using engine::CurveKind;
using engine::Vec3;

QString tr(const char* text)
{
    return QCoreApplication::translate("Editor", text);
}

QString pointsText(const char* one, const char* many, const std::vector<int>& indices)
{
    return indices.size() == 1 ? tr(one).arg(indices.front()) : tr(many).arg(indices.size());
}

// A point off the plane z = 0 for a plane curve that may become 3-D (graphs stay in the plane).
bool leavesPlane(const CurveData& c, const Vec3& p)
{
    return c.spec.dimension == 2 && p.z() != 0.0 && !engine::isGraphKind(c.spec.kind);
}

// Anchor, control, control for a straight Bézier segment from `from` to `to` (controls at thirds).
std::vector<Vec3> straightBezierTail(const Vec3& from, const Vec3& to)
{
    return {from + (to - from) / 3.0, from + 2.0 * (to - from) / 3.0, to};
}

// A tangent for a new Hermite point between its neighbours (Catmull-Rom style).
Vec3 neighbourTangent(const engine::CurveSpec& spec, int index)
{
    const int n = static_cast<int>(spec.points.size());
    if (n == 0)
        return Vec3(1, 0, 0);
    const Vec3& before = spec.points[static_cast<std::size_t>(std::clamp(index - 1, 0, n - 1))];
    const Vec3& after = spec.points[static_cast<std::size_t>(std::clamp(index, 0, n - 1))];
    const Vec3 m = 0.5 * (after - before);
    return m.squaredNorm() > 0.0 ? m : Vec3(1, 0, 0);
}

// The points a deletion really removes: a Bézier anchor goes with its two controls, a lone
// control cannot go (the curve would lose its structure).
std::vector<int> expandedForBezier(const engine::CurveSpec& spec, const std::vector<int>& indices)
{
    const int n = static_cast<int>(spec.points.size());
    std::vector<int> out;
    for (int i : indices) {
        if (i % 3 != 0)
            continue;
        if (!spec.closed && i == 0)
            out.insert(out.end(), {0, 1, 2});
        else if (!spec.closed && i == n - 1)
            out.insert(out.end(), {n - 3, n - 2, n - 1});
        else
            out.insert(out.end(), {(i - 1 + n) % n, i, (i + 1) % n});
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    out.erase(std::remove_if(out.begin(), out.end(), [n](int i) { return i < 0 || i >= n; }), out.end());
    return out;
}

// What a drag of Bézier points moves besides them, appending those points to `indices`: a dragged
// anchor carries its handles, a dragged handle of a smooth or symmetric node turns its partner.
std::vector<PointDrag::Follower> nodeFollowers(const engine::CurveSpec& spec, std::vector<int>& indices)
{
    using Follower = PointDrag::Follower;
    std::vector<Follower> followers;
    if (spec.kind != CurveKind::Bezier)
        return followers;
    const int n = static_cast<int>(spec.points.size());
    const std::vector<int> dragged = indices;
    std::vector<bool> moving(std::size_t(n), false);
    for (int i : dragged)
        moving[std::size_t(i)] = true;
    const auto follow = [&](int point, Follower f) {
        if (point < 0 || moving[std::size_t(point)])
            return;
        moving[std::size_t(point)] = true;
        indices.push_back(point);
        followers.push_back(f);
    };
    for (int lead = 0; lead < int(dragged.size()); ++lead) {
        const int i = dragged[std::size_t(lead)];
        if (i % 3 == 0) {
            const engine::AnchorHandles h = engine::handlesOf(spec, i);
            follow(h.in, {Follower::Rule::Carried, lead});
            follow(h.out, {Follower::Rule::Carried, lead});
        }
    }
    for (int lead = 0; lead < int(dragged.size()); ++lead) {
        const int i = dragged[std::size_t(lead)];
        if (i % 3 == 0)
            continue;
        const int anchor = engine::anchorOf(spec, i);
        const engine::NodeType type = engine::nodeTypeAt(spec, anchor);
        if (moving[std::size_t(anchor)] || type == engine::NodeType::Corner)
            continue;
        const engine::AnchorHandles h = engine::handlesOf(spec, anchor);
        follow(h.in == i ? h.out : h.in, {Follower::Rule::Partner, lead, anchor, type});
    }
    return followers;
}

bool validIndices(std::size_t size, const std::vector<int>& indices)
{
    return std::all_of(indices.begin(), indices.end(), [size](int i) { return i >= 0 && std::size_t(i) < size; });
}

}  // namespace

bool Editor::appendPoint(CurveId id, const Vec3& p)
{
    const CurveData* c = editable(id);
    if (!c)
        return false;
    if (leavesPlane(*c, p)) {  // placed out of its plane (a side view): 3-D first, one step
        const MacroGuard step(m_document.undoStack(), tr("Add point %1 (the curve becomes 3-D)").arg(c->spec.points.size()));
        return setDimension(id, 3) && appendPoint(id, p);
    }
    const engine::CurveSpec& spec = c->spec;
    const int n = static_cast<int>(spec.points.size());
    const Vec3 point = spec.dimension == 2 ? Vec3(p.x(), p.y(), 0.0) : p;
    PointRun run{n, {point}, {}, {}, {}};
    if (spec.kind == CurveKind::Bezier && n > 0) {
        // a new anchor with straight controls; a closed curve gets it before its closing segment
        const int anchor = spec.closed ? n - 3 : n - 1;
        run.index = spec.closed ? n - 2 : n;
        run.points = straightBezierTail(spec.points[static_cast<std::size_t>(std::max(anchor, 0))], point);
    }
    if (spec.kind == CurveKind::Hermite)
        run.tangents = {n > 0 ? Vec3(point - spec.points.back()) : Vec3(1, 0, 0)};
    m_document.undoStack().push(new InsertPointsCommand(m_document, id, {run}, tr("Add point %1").arg(run.index)));
    return true;
}

bool Editor::insertPoint(CurveId id, int index, const Vec3& p)
{
    const CurveData* c = editable(id);
    if (!c)
        return false;
    if (leavesPlane(*c, p)) {
        const MacroGuard step(m_document.undoStack(), tr("Insert point %1 (the curve becomes 3-D)").arg(index));
        return setDimension(id, 3) && insertPoint(id, index, p);
    }
    const engine::CurveSpec& spec = c->spec;
    index = std::clamp(index, 0, static_cast<int>(spec.points.size()));
    const Vec3 point = spec.dimension == 2 ? Vec3(p.x(), p.y(), 0.0) : p;
    PointRun run{index, {point}, {}, {}, {}};
    if (spec.kind == CurveKind::Hermite)
        run.tangents = {neighbourTangent(spec, index)};
    m_document.undoStack().push(new InsertPointsCommand(m_document, id, {run}, tr("Insert point %1").arg(index)));
    return true;
}

std::optional<int> Editor::insertPointOnCurve(CurveId id, int segment, double t)
{
    const CurveData* c = editable(id);
    const engine::PiecewiseCurve* curve = m_document.solved(id);
    if (!c || !curve || curve->segmentCount() == 0)
        return std::nullopt;
    const engine::PointInsertion insertion = engine::insertedOnCurve(c->spec, *curve, segment, t);
    const QString text = tr("Insert point on %1").arg(c->name);
    if (c->spec.kind != CurveKind::Bezier) {
        PointRun run{insertion.index, {insertion.spec.points[static_cast<std::size_t>(insertion.index)]}, {}, {}, {}};
        if (c->spec.kind == CurveKind::Hermite)
            run.tangents = {insertion.spec.tangents[static_cast<std::size_t>(insertion.index)]};
        m_document.undoStack().push(new InsertPointsCommand(m_document, id, {run}, text));
        return insertion.index;
    }
    // an exact split: the segment's two controls move, an anchor with two controls is inserted
    const int base = 3 * std::clamp(segment, 0, curve->segmentCount() - 1);
    const int n = static_cast<int>(c->spec.points.size());
    const std::vector<int> controls{base + 1, (base + 2) % n};
    const std::vector<Vec3> moved{insertion.spec.points[static_cast<std::size_t>(base + 1)],
                                  insertion.spec.points[static_cast<std::size_t>(base + 5) % insertion.spec.points.size()]};
    const MacroGuard macro(m_document.undoStack(), text);
    m_document.undoStack().push(new MovePointsCommand(m_document, id, MovePointsCommand::Target::Points, controls,
                                                      moved, text));
    // the new anchor is smooth: de Casteljau's handles are collinear
    PointRun run{base + 2, {insertion.spec.points.begin() + base + 2, insertion.spec.points.begin() + base + 5}, {},
                 {engine::NodeType::Smooth}, {}};
    m_document.undoStack().push(new InsertPointsCommand(m_document, id, {run}, text));
    return insertion.index;
}

bool Editor::movePoints(CurveId id, std::vector<int> indices, std::vector<Vec3> to)
{
    const CurveData* c = editable(id);
    if (!c || indices.empty() || indices.size() != to.size() || !validIndices(c->spec.points.size(), indices))
        return false;
    const QString text = pointsText("Move point %1", "Move %1 points", indices);
    m_document.undoStack().push(new MovePointsCommand(m_document, id, MovePointsCommand::Target::Points,
                                                      std::move(indices), std::move(to), text));
    return true;
}

bool Editor::setPointCoordinates(CurveId id, int index, const Vec3& p)
{
    const CurveData* c = editable(id);
    if (!c || !validIndices(c->spec.points.size(), {index}))
        return false;
    m_document.undoStack().push(new MovePointsCommand(m_document, id, MovePointsCommand::Target::Points, {index},
                                                      {p}, tr("Set point %1").arg(index)));
    return true;
}

bool Editor::moveTangent(CurveId id, int index, const Vec3& tangent)
{
    const CurveData* c = editable(id);
    if (!c || !validIndices(c->spec.tangents.size(), {index}))
        return false;
    m_document.undoStack().push(new MovePointsCommand(m_document, id, MovePointsCommand::Target::Tangents, {index},
                                                      {tangent}, tr("Set tangent %1").arg(index)));
    return true;
}

std::unique_ptr<PointDrag> Editor::beginPointDrag(CurveId id, std::vector<int> indices)
{
    const CurveData* c = editable(id);
    if (!c || indices.empty() || !validIndices(c->spec.points.size(), indices))
        return nullptr;
    const QString text = pointsText("Move point %1", "Move %1 points", indices);
    std::vector<PointDrag::Follower> followers = nodeFollowers(c->spec, indices);
    std::vector<Vec3> here;
    for (int i : indices)
        here.push_back(c->spec.points[static_cast<std::size_t>(i)]);
    m_document.prepareEdits(id);  // every move of a long natural spline re-solves a window
    return std::make_unique<PointDrag>(m_document, std::make_unique<MovePointsCommand>(
        m_document, id, MovePointsCommand::Target::Points, std::move(indices), std::move(here), text), std::move(followers));
}

std::unique_ptr<PointDrag> Editor::beginTangentDrag(CurveId id, int index)
{
    const CurveData* c = editable(id);
    if (!c || !validIndices(c->spec.tangents.size(), {index}))
        return nullptr;
    return std::make_unique<PointDrag>(m_document, std::make_unique<MovePointsCommand>(
        m_document, id, MovePointsCommand::Target::Tangents, std::vector<int>{index},
        std::vector<Vec3>{c->spec.tangents[static_cast<std::size_t>(index)]}, tr("Set tangent %1").arg(index)));
}

bool Editor::deletePoints(CurveId id, std::vector<int> indices)
{
    const CurveData* c = editable(id);
    if (!c)
        return false;
    const int n = static_cast<int>(c->spec.points.size());
    indices.erase(std::remove_if(indices.begin(), indices.end(), [n](int i) { return i < 0 || i >= n; }), indices.end());
    if (c->spec.kind == CurveKind::Bezier)
        indices = expandedForBezier(c->spec, indices);
    if (indices.empty())
        return false;
    const QString text = pointsText("Delete point %1", "Delete %1 points", indices);
    const bool wrapsFirstAnchor = c->spec.kind == CurveKind::Bezier && c->spec.closed && indices.front() == 0 &&
                                  indices.back() == n - 1;
    if (wrapsFirstAnchor) {
        // the first anchor of a closed Bézier: keep anchors at multiples of three by rotating
        engine::CurveSpec spec = c->spec;
        std::vector<Vec3> kept;
        for (int i = 0; i < n; ++i)
            if (!std::binary_search(indices.begin(), indices.end(), i))
                kept.push_back(spec.points[static_cast<std::size_t>(i)]);
        std::rotate(kept.begin(), kept.begin() + 1, kept.end());  // start at the next anchor
        spec.points = std::move(kept);
        engine::eraseNodes(spec, 0, 1);  // the others keep their types, one place on
        m_document.undoStack().push(new SetSpecCommand(m_document, id, std::move(spec), text));
        return true;
    }
    m_document.undoStack().push(new RemovePointsCommand(m_document, id, std::move(indices), text));
    return true;
}

bool Editor::setNodeType(CurveId id, const std::vector<int>& points, engine::NodeType type)
{
    const CurveData* c = editable(id);
    if (!c || c->spec.kind != CurveKind::Bezier)
        return false;
    const int n = static_cast<int>(c->spec.points.size());
    std::vector<int> anchors;  // a selected handle stands for the node it belongs to
    for (int i : points)
        if (i >= 0 && i < n)
            anchors.push_back(engine::anchorOf(c->spec, i));
    std::sort(anchors.begin(), anchors.end());
    anchors.erase(std::unique(anchors.begin(), anchors.end()), anchors.end());
    if (anchors.empty())
        return false;
    engine::CurveSpec spec = c->spec;
    for (int a : anchors) {
        engine::setNodeType(spec, a, type);
        engine::enforceNodeType(spec, a, type);  // the handles line up (and even out) at once
    }
    if (spec == c->spec)
        return true;  // already so
    std::vector<int> moved;  // the handles lined up: a move, so the selection and every view keep their points
    std::vector<Vec3> to;
    for (std::size_t i = 0; i < spec.points.size(); ++i)
        if (spec.points[i] != c->spec.points[i]) {
            moved.push_back(int(i));
            to.push_back(spec.points[i]);
        }
    static const char* const names[] = {QT_TRANSLATE_NOOP("Editor", "corner"), QT_TRANSLATE_NOOP("Editor", "smooth"),
                                        QT_TRANSLATE_NOOP("Editor", "symmetric")};
    const QString name = tr(names[static_cast<int>(type)]);
    const QString text = anchors.size() == 1 ? tr("Make node %1 %2").arg(anchors.front()).arg(name)
                                             : tr("Make %1 nodes %2").arg(anchors.size()).arg(name);
    const MacroGuard step(m_document.undoStack(), text);
    if (!moved.empty())
        m_document.undoStack().push(new MovePointsCommand(m_document, id, MovePointsCommand::Target::Points,
                                                          std::move(moved), std::move(to), text));
    m_document.undoStack().push(new SetAttributeCommand<std::vector<engine::NodeType>>(
        m_document, id, attribute::nodes, &Document::setNodes, std::move(spec.nodes), text));
    return true;
}

}  // namespace curves::model
