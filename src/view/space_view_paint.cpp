// SpaceView's painting: the grid in z = 0 with the axes, the curves, the current curve's points,
// the axis triad and the view's name.

#include "engine/bezier_nodes.h"
#include "view/handle_style.h"
#include "view/scene_coordinates.h"
#include "view/space_view.h"

#include <QPaintEvent>
#include <QPainter>

#include <cmath>

namespace curves::view {

namespace {

using engine::Vec3;

const QColor axisColors[3] = {QColor(200, 60, 60), QColor(50, 150, 60), QColor(50, 90, 210)};

// 1, 2 or 5 times a power of ten, near `rough`.
double niceStep(double rough)
{
    if (!(rough > 0.0) || !std::isfinite(rough))
        return 1.0;
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    const double m = rough / power;
    return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * power;
}

QPen cosmetic(const QColor& color, double width)
{
    QPen pen(color, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

}  // namespace

void SpaceView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing);
    if (m_showGrid)
        paintGrid(painter);
    const model::CurveData* current = m_document.curve(m_selection.currentCurve());
    auto draw = [&](const model::CurveData& c) {
        if (!c.visible)
            return;
        painter.setPen(cosmetic(c.style.color, &c == current ? 2.0 : 1.5));
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(pathOf(c));
    };
    for (const model::CurveData& c : m_document.project().curves)
        if (&c != current)
            draw(c);
    if (current)
        draw(*current);  // on top
    paintPoints(painter);
    paintTriad(painter);
    paintLabel(painter);
}

void SpaceView::paintGrid(QPainter& painter) const
{
    // over the drawing's x-y extent and the origin, in steps of 1, 2 or 5 that give about ten lines
    engine::Box box = contentBox();
    box.include(Vec3::Zero());
    const double extent = std::max({box.max.x() - box.min.x(), box.max.y() - box.min.y(), 1e-9});
    const double step = niceStep(extent / 10.0);
    const double x0 = std::floor(box.min.x() / step - 1) * step, x1 = std::ceil(box.max.x() / step + 1) * step;
    const double y0 = std::floor(box.min.y() / step - 1) * step, y1 = std::ceil(box.max.y() / step + 1) * step;
    if ((x1 - x0) / step > 400 || (y1 - y0) / step > 400)
        return;  // a degenerate box: no grid rather than thousands of lines
    const engine::ViewOrientation o = m_camera.orientation();
    auto line = [&](const Vec3& a, const Vec3& b) {
        const auto p = m_camera.toScreen(a, o), q = m_camera.toScreen(b, o);
        if (p && q)
            painter.drawLine(*p, *q);
    };
    for (int pass = 0; pass < 2; ++pass) {  // minor lines first, every fifth (major) over them
        painter.setPen(cosmetic(pass == 0 ? QColor(232, 232, 238) : QColor(205, 207, 218), 1.0));
        for (double x = x0; x <= x1 + step / 2; x += step)
            if ((std::lround(x / step) % 5 == 0) == (pass == 1))
                line(Vec3(x, y0, 0), Vec3(x, y1, 0));
        for (double y = y0; y <= y1 + step / 2; y += step)
            if ((std::lround(y / step) % 5 == 0) == (pass == 1))
                line(Vec3(x0, y, 0), Vec3(x1, y, 0));
    }
    // the axes through the origin, x red, y green, z blue (z over the drawing's height, or a step)
    painter.setPen(cosmetic(axisColors[0], 1.5));
    line(Vec3(x0, 0, 0), Vec3(x1, 0, 0));
    painter.setPen(cosmetic(axisColors[1], 1.5));
    line(Vec3(0, y0, 0), Vec3(0, y1, 0));
    painter.setPen(cosmetic(axisColors[2], 1.5));
    line(Vec3(0, 0, std::min(box.min.z(), 0.0)), Vec3(0, 0, std::max(box.max.z(), step)));
}

void SpaceView::paintPoints(QPainter& painter) const
{
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    if (!c || !c->visible)
        return;
    const auto& points = c->spec.points;
    const engine::ViewOrientation o = m_camera.orientation();
    if (c->spec.kind == engine::CurveKind::Bezier) {  // each control to its anchor
        painter.setPen(cosmetic(handle_style::control, 1.0));
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (!handle_style::isBezierControl(c->spec, i))
                continue;
            const auto anchor = std::size_t(engine::anchorOf(c->spec, int(i)));
            const auto p = m_camera.toScreen(points[i], o), q = m_camera.toScreen(points[anchor], o);
            if (p && q)
                painter.drawLine(*p, *q);
        }
    }
    const double r = 4.5;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto q = m_camera.toScreen(points[i], o);
        if (!q)
            continue;
        painter.setPen(cosmetic(c->locked ? handle_style::lockedPoint : handle_style::point, 1.2));
        painter.setBrush(m_selection.isSelected(int(i)) ? handle_style::selected : QColor(Qt::white));
        if (handle_style::isBezierControl(c->spec, i))
            painter.drawEllipse(*q, r * 0.85, r * 0.85);
        else
            handle_style::drawPointMark(painter, c->spec, i, *q, r);
    }
}

void SpaceView::paintTriad(QPainter& painter) const
{
    // three axes from a corner, in the view's orientation, the one nearest the viewer last
    const engine::ViewOrientation o = m_camera.orientation();
    const QPointF origin(36, height() - 36);
    const double length = 26;
    int order[3] = {0, 1, 2};
    std::sort(std::begin(order), std::end(order), [&](int a, int b) { return o.rows(2, a) < o.rows(2, b); });
    QFont font = painter.font();
    font.setPointSizeF(8);
    font.setBold(true);
    painter.setFont(font);
    for (int axis : order) {
        const QPointF tip = origin + QPointF(o.rows(0, axis), -o.rows(1, axis)) * length;
        painter.setPen(cosmetic(axisColors[axis], 2.0));
        painter.drawLine(origin, tip);
        const QPointF away = tip + QPointF(o.rows(0, axis), -o.rows(1, axis)) * 8.0;
        painter.drawText(QRectF(away.x() - 6, away.y() - 7, 12, 14), Qt::AlignCenter, QString(QLatin1Char(char('x' + axis))));
    }
}

void SpaceView::paintLabel(QPainter& painter) const
{
    QFont font = this->font();
    font.setPointSizeF(7.5);  // as the 2-D views' names
    painter.setFont(font);
    painter.setPen(QColor(90, 90, 110));
    painter.drawText(rect().adjusted(0, 4, -8, 0), Qt::AlignTop | Qt::AlignRight,  // where the 2-D views name theirs
                     m_camera.perspective ? tr("3-D   perspective") : tr("3-D   orthographic"));
    if (m_activePane) {
        painter.setPen(QPen(activePaneColor, 2));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(QRectF(rect()).adjusted(1, 1, -1, -1));
    }
}

}  // namespace curves::view
