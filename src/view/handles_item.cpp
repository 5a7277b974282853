#include "view/handles_item.h"

#include "engine/bezier_nodes.h"
#include "view/handle_style.h"
#include "view/scene_coordinates.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace curves::view {

namespace {

using engine::CurveKind;

const QColor& pointColor = handle_style::point;
const QColor& controlColor = handle_style::control;
const QColor& selectedColor = handle_style::selected;
const QColor& hoverColor = handle_style::hover;
using handle_style::isBezierControl;

}  // namespace

HandlesItem::HandlesItem(const model::Document& document, const model::Selection& selection, const Projection& view)
    : m_document(document), m_selection(selection), m_view(&view)
{
    setFlag(ItemUsesExtendedStyleOption);
    setZValue(1e6);  // above every curve
}

const model::CurveData* HandlesItem::data() const
{
    return m_document.curve(m_curve);
}

QPointF HandlesItem::tangentKnob(const engine::Vec3& point, const engine::Vec3& tangent, const Projection& view)
{
    return view.toScene(point + tangent / 3.0);
}

void HandlesItem::setCurve(model::CurveId id)
{
    m_curve = id;
    m_hovered.reset();
    refresh();
}

void HandlesItem::setPixelSize(double sceneUnitsPerPixel)
{
    if (sceneUnitsPerPixel == m_pixel)
        return;
    m_pixel = sceneUnitsPerPixel;
    refresh();  // the bounds hold the markers, whose size is fixed in pixels
}

void HandlesItem::setHovered(std::optional<HandleRef> handle)
{
    if (handle == m_hovered)
        return;
    m_hovered = handle;
    update();
}

QRectF HandlesItem::markerRect(const QPointF& at) const
{
    const double r = 2.0 * hitPixels * m_pixel;
    return {at.x() - r, at.y() - r, 2 * r, 2 * r};
}

bool HandlesItem::isCrowded(int index) const
{
    const model::CurveData* c = data();
    return c && crowdedAt(*c, index);
}

bool HandlesItem::crowdedAt(const model::CurveData& c, int index) const
{
    const int n = int(m_points.size());
    if (n < 2 || std::size_t(n) != c.spec.points.size() || index < 0 || index >= n)
        return false;
    const bool bezier = c.spec.kind == CurveKind::Bezier;
    const int at = bezier ? engine::anchorOf(c.spec, index) : index;  // a control goes with its anchor
    const int step = bezier ? 3 : 1;
    const double reach = crowdedPixels * m_pixel;
    bool neighboured = false;
    for (int j : {at - step, at + step}) {
        if (c.spec.closed)
            j = ((j % n) + n) % n;
        else if (j < 0 || j >= n)
            continue;
        if (j == at)
            continue;
        neighboured = true;
        const QPointF d = m_points[std::size_t(j)] - m_points[std::size_t(at)];
        if (d.x() * d.x() + d.y() * d.y() >= reach * reach)
            return false;  // room on one side at least: a marker that can be told apart
    }
    return neighboured && !m_selection.isSelected(index);
}

namespace {

// A tangent knob at point i: every Hermite point has one, a Hobby point where its direction is given.
bool hasKnob(const engine::CurveSpec& spec, std::size_t i)
{
    if (i >= spec.tangents.size())
        return false;
    return spec.kind == CurveKind::Hermite || (engine::takesGivenDirections(spec.kind) && !spec.tangents[i].isZero());
}

bool hasKnobs(const engine::CurveSpec& spec)
{
    return spec.kind == CurveKind::Hermite || engine::takesGivenDirections(spec.kind);
}

}  // namespace

void HandlesItem::cache(std::size_t first, std::size_t last)
{
    const model::CurveData* c = data();
    const auto& points = c->spec.points;
    const bool knobs = hasKnobs(c->spec);
    for (std::size_t i = first; i <= last && i < points.size(); ++i) {
        m_points[i] = m_view->toScene(points[i]);
        if (knobs)
            m_knobs[i] = hasKnob(c->spec, i) ? tangentKnob(points[i], c->spec.tangents[i], *m_view) : m_points[i];
    }
}

void HandlesItem::refresh()
{
    const model::CurveData* c = data();
    const std::size_t n = c ? c->spec.points.size() : 0;
    m_points.assign(n, QPointF());
    m_knobs.assign(c && hasKnobs(c->spec) ? n : 0, QPointF());  // other kinds have none
    QRectF r;
    if (n > 0) {
        cache(0, n - 1);
        const auto& spec = c->spec;
        engine::Box box = engine::boundingBox(std::span<const engine::Vec3>(spec.points));
        for (std::size_t i = 0; i < n; ++i)  // the tangent knobs, at p + m / 3
            if (hasKnob(spec, i))
                box.include(engine::Vec3(spec.points[i] + spec.tangents[i] / 3.0));
        const double pad = 2 * hitPixels * m_pixel;
        r = m_view->sceneRect(box).adjusted(-pad, -pad, pad, pad);
    }
    if (r != m_bounds) {
        prepareGeometryChange();
        m_bounds = r;
    }
    update();
}

void HandlesItem::refreshPoints(int first, int last)
{
    const model::CurveData* c = data();
    const int n = c ? int(c->spec.points.size()) : 0;
    // the handle lines reach the neighbours (Bézier controls to their anchors), round the ends of
    // a closed curve; whether a marker is crowded depends on its neighbouring anchors, and a
    // Bézier anchor's controls go with it
    const bool closed = c && c->spec.closed;
    const int reach = c && c->spec.kind == CurveKind::Bezier ? 5 : 2;
    int lo = first - reach, hi = last + reach;
    if (!closed) {
        lo = std::max(0, lo);
        hi = std::min(n - 1, hi);
    }
    if (n != int(m_points.size()) || hi - lo + 1 >= n) {
        refresh();
        return;
    }
    auto at = [n](int i) { return std::size_t(((i % n) + n) % n); };
    QRectF dirty;
    auto include = [&] {
        for (int i = lo; i <= hi; ++i)
            dirty = dirty.united(markerRect(m_points[at(i)])).united(markerRect(m_knobs.empty() ? m_points[at(i)] : m_knobs[at(i)]));
    };
    include();
    for (int i = lo; i <= hi; ++i)
        cache(at(i), at(i));
    include();
    if (!m_bounds.contains(dirty)) {
        refresh();
        return;
    }
    update(dirty);
}

QRectF HandlesItem::boundingRect() const
{
    return m_bounds;
}

std::optional<HandleRef> HandlesItem::handleAt(const QPointF& scenePos) const
{
    const model::CurveData* c = data();
    if (!c)
        return std::nullopt;
    const double reach = hitPixels * m_pixel;
    double best = reach * reach;
    std::optional<HandleRef> found;
    auto consider = [&](const QPointF& q, HandleRef ref) {
        const QPointF d = q - scenePos;
        const double d2 = d.x() * d.x() + d.y() * d.y();
        if (d2 <= best) {
            best = d2;
            found = ref;
        }
    };
    const auto& points = c->spec.points;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!crowdedAt(*c, int(i)))  // what is not drawn is not grabbed
            consider(m_view->toScene(points[i]), {HandleRef::Kind::Point, int(i)});
    for (std::size_t i = 0; i < points.size(); ++i)
        if (hasKnob(c->spec, i) && !crowdedAt(*c, int(i)))
            consider(tangentKnob(points[i], c->spec.tangents[i], *m_view), {HandleRef::Kind::Tangent, int(i)});
    return found;
}

std::vector<int> HandlesItem::pointsIn(const QRectF& sceneRect) const
{
    std::vector<int> inside;
    const model::CurveData* c = data();
    if (!c)
        return inside;
    const QRectF r = sceneRect.normalized();
    for (std::size_t i = 0; i < c->spec.points.size(); ++i)
        if (r.contains(m_view->toScene(c->spec.points[i])))
            inside.push_back(int(i));
    return inside;
}

void HandlesItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const model::CurveData* c = data();
    if (!c || !c->visible)
        return;
    const double pixel = 1.0 / std::max(painter->worldTransform().m11(), 1e-12);
    const QRectF exposed = option->exposedRect.adjusted(-10 * pixel, -10 * pixel, 10 * pixel, 10 * pixel);
    const auto& spec = c->spec;
    const auto& points = spec.points;
    // too many handles in the whole view are not drawn (the decision must not depend on how
    // much of the view this repaint covers, or a partial repaint would draw what a full one hides)
    const QRectF view = painter->worldTransform().inverted().mapRect(QRectF(0, 0, painter->device()->width(), painter->device()->height()));
    // where each handle is on the canvas: the cached positions (kept in step with every change)
    const bool cached = m_points.size() == points.size();
    auto at = [&](std::size_t i) { return cached ? m_points[i] : m_view->toScene(points[i]); };
    int inView = 0;
    for (std::size_t i = 0; i < points.size() && inView <= denseThreshold; ++i)
        inView += view.contains(at(i)) ? 1 : 0;
    if (inView > denseThreshold)
        return;  // too dense to see or grab: they appear as the zoom makes them usable
    std::vector<int> visible;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (exposed.contains(at(i)) && !crowdedAt(*c, int(i)))
            visible.push_back(int(i));
    painter->setRenderHint(QPainter::Antialiasing);
    // every pen here is cosmetic (its width in pixels): handles have a screen size, and cosmetic
    // strokes are many times cheaper to draw
    auto pen = [](const QColor& color, double widthPixels) {
        QPen p(color, widthPixels, Qt::SolidLine, Qt::RoundCap);
        p.setCosmetic(true);
        return p;
    };

    // handle lines: Bézier controls to their anchors, Hermite knobs to their points
    painter->setPen(pen(controlColor, 1.0));
    // every line that crosses the exposed area, though neither of its ends may lie in it (a
    // partial repaint, under a rubber band or the Transform frame, would leave a gap)
    const auto drawIfExposed = [&](const QPointF& a, const QPointF& b) {
        if (QRectF(a, b).normalized().adjusted(-pixel, -pixel, pixel, pixel).intersects(exposed))
            painter->drawLine(a, b);
    };
    if (spec.kind == CurveKind::Bezier) {
        for (std::size_t i = 0; i < points.size(); ++i)
            if (i % 3 != 0 && !crowdedAt(*c, int(i))) {
                const auto anchor = std::size_t(engine::anchorOf(spec, int(i)));
                drawIfExposed(at(i), at(anchor));
            }
    } else if (hasKnobs(spec)) {
        for (std::size_t i = 0; i < points.size(); ++i)
            if (hasKnob(spec, i) && !crowdedAt(*c, int(i)))
                drawIfExposed(m_view->toScene(points[i]), tangentKnob(points[i], spec.tangents[i], *m_view));
    }
    const double r = markerPixels * pixel;
    const bool editable = !c->locked;
    for (int i : visible) {
        const QPointF q = at(std::size_t(i));
        const bool selected = m_selection.isSelected(i);
        const bool hovered = m_hovered && m_hovered->kind == HandleRef::Kind::Point && m_hovered->index == i;
        const double size = hovered ? r * 1.35 : r;
        painter->setPen(pen(hovered ? hoverColor : (editable ? pointColor : handle_style::lockedPoint), 1.2));
        painter->setBrush(selected ? selectedColor : QColor(255, 255, 255));
        if (isBezierControl(spec, std::size_t(i)))
            painter->drawEllipse(q, size * 0.85, size * 0.85);
        else
            handle_style::drawPointMark(*painter, spec, std::size_t(i), q, size);
        if (hasKnob(spec, std::size_t(i))) {
            const bool knobHovered = m_hovered && m_hovered->kind == HandleRef::Kind::Tangent && m_hovered->index == i;
            painter->setPen(pen(knobHovered ? hoverColor : controlColor, 1.2));
            painter->setBrush(QColor(255, 255, 255));
            const double k = knobHovered ? r * 1.2 : r * 0.85;
            painter->drawEllipse(tangentKnob(points[std::size_t(i)], spec.tangents[std::size_t(i)], *m_view), k, k);
        }
    }
}

}  // namespace curves::view
