#include "model/document.h"

#include "engine/bezier_nodes.h"
#include "engine/hobby.h"

#include <QtGlobal>

#include <algorithm>
#include <climits>

namespace curves::model {

namespace {

engine::BuildResult solve(const engine::CurveSpec& spec)
{
    return engine::PiecewiseCurve::build(spec);
}

CurveChanges specChanges(const engine::CurveSpec& a, const engine::CurveSpec& b)
{
    CurveChanges c;
    if (a.kind != b.kind)
        c |= CurveChange::Kind;
    if (a.closed != b.closed)
        c |= CurveChange::Closed;
    if (a.dimension != b.dimension)
        c |= CurveChange::Dimension;
    if (a.parameterization != b.parameterization)
        c |= CurveChange::Parameterization;
    if (a.tension != b.tension)
        c |= CurveChange::Tension;
    if (!(a.start == b.start) || !(a.end == b.end))
        c |= CurveChange::EndConditions;
    if (a.points != b.points || a.tangents != b.tangents)
        c |= CurveChange::Points;
    if (a.tensions != b.tensions)
        c |= CurveChange::Tension;
    if (a.nodes != b.nodes)
        c |= CurveChange::Nodes;
    return c;
}

// A Hobby spline's tensions for `count` points inserted at `index`: the run's, or 1 (only kept
// when some point has another).
void insertTensions(engine::CurveSpec& spec, int index, int count, const std::vector<double>& tensions)
{
    const bool given = tensions.size() == std::size_t(count);
    if (spec.tensions.empty() && !(given && std::any_of(tensions.begin(), tensions.end(), [](double t) { return t != engine::defaultHobbyTension; })))
        return;
    if (spec.tensions.empty())
        spec.tensions.assign(spec.points.size() - std::size_t(count), engine::defaultHobbyTension);
    const auto at = spec.tensions.begin() + std::min<int>(index, int(spec.tensions.size()));
    if (given)
        spec.tensions.insert(at, tensions.begin(), tensions.end());
    else
        spec.tensions.insert(at, std::size_t(count), engine::defaultHobbyTension);
}

}  // namespace

Document::Document(QObject* parent) : QObject(parent) {}

Document::~Document() = default;

int Document::rowOf(CurveId id) const noexcept
{
    if (id.value < m_idBase || id.value - m_idBase >= m_rowOfId.size())
        return -1;
    return m_rowOfId[static_cast<std::size_t>(id.value - m_idBase)];
}

void Document::indexRows(int first, int last)
{
    for (int row = first; row < last; ++row) {
        const quint64 id = m_project.curves[static_cast<std::size_t>(row)].id.value;
        Q_ASSERT_X(id >= m_idBase, "Document", "a curve's id was allocated before the document was reset");
        const auto k = static_cast<std::size_t>(id - m_idBase);
        if (k >= m_rowOfId.size())
            m_rowOfId.resize(std::max<std::size_t>(k + 1, m_rowOfId.size() * 2), -1);
        m_rowOfId[k] = row;
    }
}

int Document::requireRow(CurveId id) const
{
    const int row = rowOf(id);
    Q_ASSERT_X(row >= 0, "Document", "a command refers to a curve that is not in the document");
    return row;
}

const CurveData* Document::curve(CurveId id) const noexcept
{
    const int row = rowOf(id);
    return row < 0 ? nullptr : &m_project.curves[static_cast<std::size_t>(row)];
}

const engine::PiecewiseCurve* Document::solved(CurveId id) const noexcept
{
    const int row = rowOf(id);
    return row < 0 ? nullptr : std::get_if<engine::PiecewiseCurve>(&m_geometry[static_cast<std::size_t>(row)]);
}

const engine::SpecError* Document::problem(CurveId id) const noexcept
{
    const int row = rowOf(id);
    return row < 0 ? nullptr : std::get_if<engine::SpecError>(&m_geometry[static_cast<std::size_t>(row)]);
}

void Document::reset(Project project)
{
    emit modelAboutToBeReset();
    m_undoStack.clear();
    m_idBase = m_nextId;
    for (CurveData& c : project.curves)
        c.id = allocateId();
    m_project = std::move(project);
    m_rowOfId.assign(m_project.curves.size(), -1);
    indexRows(0, curveCount());
    m_geometry.clear();
    m_geometry.reserve(m_project.curves.size());
    for (const CurveData& c : m_project.curves)
        m_geometry.push_back(solve(c.spec));
    emit modelReset();
}

void Document::beginLiveEdit(CurveId id)
{
    emit liveEditBegan(id);
}

void Document::endLiveEdit(CurveId id)
{
    emit liveEditEnded(id);
}

void Document::prepareEdits(CurveId id)
{
    const int row = rowOf(id);
    if (row < 0)
        return;
    auto& geometry = m_geometry[static_cast<std::size_t>(row)];
    if (auto* curve = std::get_if<engine::PiecewiseCurve>(&geometry))
        geometry = engine::PiecewiseCurve::preparedForEdits(std::move(*curve), m_project.curves[static_cast<std::size_t>(row)].spec);
}

void Document::resolveAll(int row)
{
    const auto r = static_cast<std::size_t>(row);
    m_geometry[r] = solve(m_project.curves[r].spec);
    const auto* curve = std::get_if<engine::PiecewiseCurve>(&m_geometry[r]);
    emit geometryChanged(m_project.curves[r].id, 0, curve ? curve->segmentCount() : 0);
}

void Document::resolvePoints(int row, int firstPoint, int lastPoint)
{
    const auto r = static_cast<std::size_t>(row);
    auto* previous = std::get_if<engine::PiecewiseCurve>(&m_geometry[r]);
    if (!previous) {  // unsolvable until now: a full solve, which may succeed
        resolveAll(row);
        return;
    }
    engine::Rebuilt rebuilt = engine::PiecewiseCurve::rebuild(std::move(*previous), m_project.curves[r].spec, firstPoint, lastPoint);
    m_geometry[r] = std::move(rebuilt.curve);
    const auto* curve = std::get_if<engine::PiecewiseCurve>(&m_geometry[r]);
    // a curve that became unsolvable changed everywhere: it is drawn differently as a whole
    const engine::SegmentRange range = curve ? rebuilt.resolved : engine::SegmentRange{0, 0};
    emit geometryChanged(m_project.curves[r].id, range.first, range.count);
}

void Document::insertCurve(CurveData curve, int row)
{
    row = std::clamp(row, 0, curveCount());
    if (!curve.id.isValid())
        curve.id = allocateId();
    emit curveAboutToBeInserted(row);
    const CurveId id = curve.id;
    engine::fitNodes(curve.spec);
    m_geometry.insert(m_geometry.begin() + row, solve(curve.spec));
    m_project.curves.insert(m_project.curves.begin() + row, std::move(curve));
    indexRows(row, curveCount());  // O(1) for an append, the common case
    emit curveInserted(id, row);
}

CurveData Document::takeCurve(CurveId id)
{
    const int row = requireRow(id);
    if (row < 0)
        return {};
    emit curveAboutToBeRemoved(id, row);
    CurveData taken = std::move(m_project.curves[static_cast<std::size_t>(row)]);
    m_project.curves.erase(m_project.curves.begin() + row);
    m_geometry.erase(m_geometry.begin() + row);
    m_rowOfId[static_cast<std::size_t>(id.value - m_idBase)] = -1;
    indexRows(row, curveCount());
    emit curveRemoved(id, row);
    return taken;
}

void Document::moveCurve(CurveId id, int toRow)
{
    const int from = requireRow(id);
    if (from < 0)
        return;
    toRow = std::clamp(toRow, 0, curveCount() - 1);
    if (from == toRow)
        return;
    emit curveAboutToBeMoved(id, from, toRow);
    auto rotate = [&](auto& v) {
        if (from < toRow)
            std::rotate(v.begin() + from, v.begin() + from + 1, v.begin() + toRow + 1);
        else
            std::rotate(v.begin() + toRow, v.begin() + from, v.begin() + from + 1);
    };
    rotate(m_project.curves);
    rotate(m_geometry);
    indexRows(std::min(from, toRow), std::max(from, toRow) + 1);
    emit curveMoved(id, from, toRow);
}

void Document::assignAt(CurveId id, std::vector<engine::Vec3> engine::CurveSpec::*list, std::span<const int> indices,
                        std::span<const engine::Vec3> values)
{
    const int row = requireRow(id);
    if (row < 0)
        return;
    auto& target = m_project.curves[static_cast<std::size_t>(row)].spec.*list;
    int lo = INT_MAX, hi = -1;
    for (std::size_t k = 0; k < indices.size(); ++k) {
        target[static_cast<std::size_t>(indices[k])] = canonical(values[k]);
        lo = std::min(lo, indices[k]);
        hi = std::max(hi, indices[k]);
    }
    if (hi < 0)
        return;
    resolvePoints(row, lo, hi);
    emit pointsChanged(id, lo, hi);
}

void Document::setPoints(CurveId id, std::span<const int> indices, std::span<const engine::Vec3> points)
{
    assignAt(id, &engine::CurveSpec::points, indices, points);
}

void Document::setTangents(CurveId id, std::span<const int> indices, std::span<const engine::Vec3> tangents)
{
    assignAt(id, &engine::CurveSpec::tangents, indices, tangents);
}

void Document::insertPoints(CurveId id, std::span<const PointRun> runs)
{
    const int row = requireRow(id);
    if (row < 0 || runs.empty())
        return;
    auto& spec = m_project.curves[static_cast<std::size_t>(row)].spec;
    const bool notify = int(runs.size()) <= maxNotifiedRuns;
    for (const PointRun& run : runs) {
        const int count = static_cast<int>(run.points.size());
        if (notify)
            emit pointsAboutToBeInserted(id, run.index, count);
        auto at = spec.points.insert(spec.points.begin() + run.index, run.points.begin(), run.points.end());
        for (int k = 0; k < count; ++k, ++at)
            *at = canonical(*at);
        if (!run.tangents.empty()) {
            const int t = std::min<int>(run.index, int(spec.tangents.size()));
            auto m = spec.tangents.insert(spec.tangents.begin() + t, run.tangents.begin(), run.tangents.end());
            for (std::size_t k = 0; k < run.tangents.size(); ++k, ++m)
                *m = canonical(*m);
        } else if (engine::takesGivenDirections(spec.kind) && !spec.tangents.empty()) {
            spec.tangents.insert(spec.tangents.begin() + std::min<int>(run.index, int(spec.tangents.size())), std::size_t(count),
                                 engine::Vec3::Zero());  // free
        }
        insertTensions(spec, run.index, count, run.tensions);
        engine::insertNodes(spec, run.index, count, run.nodes);
        if (notify)
            emit pointsInserted(id, run.index, count);
    }
    resolveAll(row);  // the segment count changed: every later segment index moved
    if (!notify)
        emit curveChanged(id, CurveChange::Points);
}

void Document::removePoints(CurveId id, std::span<const PointRun> runs)
{
    const int row = requireRow(id);
    if (row < 0 || runs.empty())
        return;
    auto& spec = m_project.curves[static_cast<std::size_t>(row)].spec;
    const bool notify = int(runs.size()) <= maxNotifiedRuns;
    for (auto run = runs.rbegin(); run != runs.rend(); ++run) {  // from the back: indices stay valid
        const int count = static_cast<int>(run->points.size());
        if (notify)
            emit pointsAboutToBeRemoved(id, run->index, count);
        engine::eraseNodes(spec, run->index, count);
        spec.points.erase(spec.points.begin() + run->index, spec.points.begin() + run->index + count);
        const int t = std::min<int>(run->index, int(spec.tangents.size()));
        const int tEnd = std::min<int>(run->index + count, int(spec.tangents.size()));
        spec.tangents.erase(spec.tangents.begin() + t, spec.tangents.begin() + tEnd);
        const int s = std::min<int>(run->index, int(spec.tensions.size()));
        const int sEnd = std::min<int>(run->index + count, int(spec.tensions.size()));
        spec.tensions.erase(spec.tensions.begin() + s, spec.tensions.begin() + sEnd);
        if (notify)
            emit pointsRemoved(id, run->index, count);
    }
    resolveAll(row);
    if (!notify)
        emit curveChanged(id, CurveChange::Points);
}

void Document::setSpec(CurveId id, engine::CurveSpec spec)
{
    const int row = requireRow(id);
    if (row < 0)
        return;
    auto& current = m_project.curves[static_cast<std::size_t>(row)].spec;
    for (engine::Vec3& p : spec.points)
        p = canonical(p);
    for (engine::Vec3& m : spec.tangents)
        m = canonical(m);
    engine::fitNodes(spec);
    const CurveChanges changes = specChanges(current, spec);
    if (!changes)
        return;
    current = std::move(spec);
    resolveAll(row);
    emit curveChanged(id, changes);
}

void Document::setNodes(CurveId id, std::vector<engine::NodeType> nodes)
{
    const int row = requireRow(id);
    if (row < 0)
        return;
    auto& spec = m_project.curves[static_cast<std::size_t>(row)].spec;
    std::swap(spec.nodes, nodes);
    engine::fitNodes(spec);
    if (spec.nodes != nodes)
        emit curveChanged(id, CurveChange::Nodes);
}

void Document::setProperties(CurveId id, const CurveProperties& properties)
{
    const int row = requireRow(id);
    if (row < 0)
        return;
    auto& spec = m_project.curves[static_cast<std::size_t>(row)].spec;
    const engine::CurveSpec before = withProperties(engine::CurveSpec{}, propertiesOf(spec));
    const CurveChanges changes = specChanges(before, withProperties(engine::CurveSpec{}, properties));
    if (!changes)
        return;
    spec = withProperties(std::move(spec), properties);
    resolveAll(row);
    emit curveChanged(id, changes);
}

template <typename T>
void Document::setAttribute(CurveId id, T CurveData::*field, T value, CurveChange change)
{
    const int row = requireRow(id);
    if (row < 0)
        return;
    CurveData& c = m_project.curves[static_cast<std::size_t>(row)];
    if (c.*field == value)
        return;
    c.*field = std::move(value);
    emit curveChanged(id, change);
}

void Document::setName(CurveId id, QString name)
{
    setAttribute(id, &CurveData::name, std::move(name), CurveChange::Name);
}

void Document::setStyle(CurveId id, CurveStyle style)
{
    setAttribute(id, &CurveData::style, std::move(style), CurveChange::Style);
}

void Document::setVisible(CurveId id, bool visible)
{
    setAttribute(id, &CurveData::visible, visible, CurveChange::Visibility);
}

void Document::setLocked(CurveId id, bool locked)
{
    setAttribute(id, &CurveData::locked, locked, CurveChange::Lock);
}

void Document::setUnits(Units units)
{
    if (m_project.units == units)
        return;
    m_project.units = units;
    emit documentPropertiesChanged();
}

void Document::setTitle(QString title)
{
    if (m_project.title == title)
        return;
    m_project.title = std::move(title);
    emit documentPropertiesChanged();
}

}  // namespace curves::model
