#include "model/selection.h"

#include <algorithm>

namespace curves::model {

namespace {
void normalize(std::vector<int>& v)
{
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}
}  // namespace

Selection::Selection(const Document& document, QObject* parent) : QObject(parent), m_document(document)
{
    connect(&document, &Document::modelReset, this, [this] {
        // a new document: nothing of the old selection survives, and everyone hears of it
        m_current = m_document.curveCount() > 0 ? m_document.curveAt(0).id : CurveId{};
        m_points.clear();
        m_curves.clear();
        if (m_current.isValid())
            m_curves.push_back(m_current);
        emit currentCurveChanged(m_current);
        emit pointsSelectionChanged();
        emit curvesSelectionChanged();
    });
    connect(&document, &Document::curveRemoved, this, [this](CurveId id, int row) {
        if (std::find(m_curves.begin(), m_curves.end(), id) != m_curves.end()) {
            std::vector<CurveId> kept = m_curves;
            kept.erase(std::find(kept.begin(), kept.end(), id));
            setCurves(std::move(kept));
        }
        if (id != m_current)
            return;
        const int count = m_document.curveCount();
        setCurrentCurve(count > 0 ? m_document.curveAt(std::min(row, count - 1)).id : CurveId{});
    });
    connect(&document, &Document::pointsInserted, this, &Selection::onPointsInserted);
    connect(&document, &Document::pointsRemoved, this, &Selection::onPointsRemoved);
    connect(&document, &Document::curveChanged, this, [this](CurveId id, CurveChanges changes) {
        if (id == m_current && changes.testFlag(CurveChange::Points))
            clearPoints();  // the point list was rewritten: old indices mean nothing
    });
}

void Selection::setCurrentCurve(CurveId id)
{
    if (id == m_current)
        return;
    m_current = id;
    m_points.clear();
    emit currentCurveChanged(id);
    emit pointsSelectionChanged();
    // a new current curve outside the whole-curve selection replaces it
    if (std::find(m_curves.begin(), m_curves.end(), id) == m_curves.end())
        setCurves(id.isValid() ? std::vector<CurveId>{id} : std::vector<CurveId>{});
}

void Selection::setCurves(std::vector<CurveId> inDocumentOrder)
{
    if (inDocumentOrder == m_curves)
        return;
    m_curves = std::move(inDocumentOrder);
    emit curvesSelectionChanged();
}

void Selection::selectCurves(std::vector<CurveId> ids)
{
    std::vector<CurveId> ordered;
    for (int row = 0; row < m_document.curveCount(); ++row)
        if (const CurveId id = m_document.curveAt(row).id; std::find(ids.begin(), ids.end(), id) != ids.end())
            ordered.push_back(id);
    const bool keepCurrent = std::find(ordered.begin(), ordered.end(), m_current) != ordered.end();
    setCurves(ordered);
    if (!keepCurrent && !ordered.empty())
        setCurrentCurve(ordered.front());
}

Selection::ShapeTarget Selection::shapeTarget() const
{
    ShapeTarget target;
    if (m_curves.size() <= 1 && m_document.curve(m_current) && !m_points.empty()) {
        target.pointsOf = m_current;
        target.points = m_points;
    } else if (!m_curves.empty()) {
        target.curves = m_curves;
    } else if (m_document.curve(m_current)) {
        target.curves = {m_current};
    }
    return target;
}

void Selection::toggleCurve(CurveId id)
{
    std::vector<CurveId> ids = m_curves;
    if (const auto at = std::find(ids.begin(), ids.end(), id); at != ids.end())
        ids.erase(at);
    else
        ids.push_back(id);
    if (ids.empty())
        return;  // the last selected curve stays: there is always a current curve to work on
    selectCurves(std::move(ids));
}

bool Selection::isSelected(int index) const
{
    return std::binary_search(m_points.begin(), m_points.end(), index);
}

void Selection::setPoints(std::vector<int> sortedUnique)
{
    if (sortedUnique == m_points)
        return;
    m_points = std::move(sortedUnique);
    emit pointsSelectionChanged();
}

void Selection::selectPoints(std::vector<int> indices, Mode mode)
{
    const CurveData* c = m_document.curve(m_current);
    const int n = c ? static_cast<int>(c->spec.points.size()) : 0;
    indices.erase(std::remove_if(indices.begin(), indices.end(), [n](int i) { return i < 0 || i >= n; }),
                  indices.end());
    normalize(indices);
    std::vector<int> result;
    switch (mode) {
    case Mode::Replace: result = std::move(indices); break;
    case Mode::Add:
        std::set_union(m_points.begin(), m_points.end(), indices.begin(), indices.end(), std::back_inserter(result));
        break;
    case Mode::Toggle:
        std::set_symmetric_difference(m_points.begin(), m_points.end(), indices.begin(), indices.end(),
                                      std::back_inserter(result));
        break;
    }
    setPoints(std::move(result));
}

void Selection::selectAllPoints()
{
    const CurveData* c = m_document.curve(m_current);
    std::vector<int> all(c ? c->spec.points.size() : 0);
    for (std::size_t i = 0; i < all.size(); ++i)
        all[i] = static_cast<int>(i);
    setPoints(std::move(all));
}

void Selection::clearPoints()
{
    setPoints({});
}

void Selection::onPointsInserted(CurveId id, int first, int count)
{
    if (id != m_current || m_points.empty())
        return;
    std::vector<int> shifted = m_points;
    for (int& i : shifted)
        if (i >= first)
            i += count;
    setPoints(std::move(shifted));
}

void Selection::onPointsRemoved(CurveId id, int first, int count)
{
    if (id != m_current || m_points.empty())
        return;
    std::vector<int> kept;
    for (int i : m_points) {
        if (i < first)
            kept.push_back(i);
        else if (i >= first + count)
            kept.push_back(i - count);
    }
    setPoints(std::move(kept));
}

}  // namespace curves::model
