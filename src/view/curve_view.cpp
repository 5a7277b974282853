#include "view/curve_view.h"

#include "view/coordinate_input.h"
#include "view/curve_scene.h"
#include "view/drag_backdrop.h"

#include <QCursor>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPainter>
#include <QScrollBar>
#include <QTimer>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace curves::view {

namespace {

constexpr double minZoom = 1e-6, maxZoom = 1e7;  // pixels per unit
constexpr double minorPixels = 10.0;            // the minor grid step is at least this on screen

// The smallest of 1, 2, 5 x 10^k at least `least`.
double niceStep(double least)
{
    const double decade = std::pow(10.0, std::floor(std::log10(least)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= least)
            return m * decade;
    return 10.0 * decade;
}

QString label(double v, double step)
{
    const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    return QString::number(std::abs(v) < step * 1e-6 ? 0.0 : v, 'f', decimals);
}

}  // namespace

CurveView::CurveView(CurveScene* scene, QWidget* parent) : QGraphicsView(scene, parent), m_scene(scene)
{
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    setViewportUpdateMode(QGraphicsView::MinimalViewportUpdate);
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setDragMode(QGraphicsView::NoDrag);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setBackgroundBrush(Qt::white);
    setCacheMode(QGraphicsView::CacheNone);
    // Qt would save and restore the painter around every item (a heap-allocated state each, a
    // tenth of the first paint of 100,000 curves); every item here sets the pen, brush and hints
    // it draws with and saves around any other change, and so does the background
    setOptimizationFlag(QGraphicsView::DontSavePainterState);
    m_backdrop = new DragBackdrop(
        *this, [this](QPainter* painter, const QRectF& rect) { paintBackground(painter, rect); },
        [scene](QPainter* painter, const QRectF& rect, double zAbove, double zBelow) { scene->paintCurves(painter, rect, zAbove, zBelow); });
    // another plane: the name in the corner, and what is in view, change
    connect(scene, &CurveScene::planeChanged, this, [this] {
        viewport()->update();
        zoomToFit();
    });
    updateSceneRect();
    zoomChangedInternally();
}

void CurveView::setActivePane(bool active)
{
    if (m_activePane == active)
        return;
    m_activePane = active;
    viewport()->update();
}

void CurveView::setUnits(model::Units units)
{
    m_units = units;
    m_backdrop->clear();
    viewport()->update();
}

void CurveView::setShowGrid(bool show)
{
    m_showGrid = show;
    m_backdrop->clear();
    resetCachedContent();
    viewport()->update();
}

double CurveView::zoom() const
{
    return transform().m11();
}

double CurveView::actualSizeZoom() const
{
    return logicalDpiX() / 25.4 * model::millimetresPerUnit(m_units);
}

void CurveView::setFixedGridStep(double step)
{
    m_fixedGridStep = std::isfinite(step) && step > 0.0 ? step : 0.0;
    m_scene->setGridStep(gridStep());
    m_backdrop->clear();
    resetCachedContent();
    viewport()->update();
}

double CurveView::gridStep() const
{
    return m_fixedGridStep > 0.0 ? m_fixedGridStep : niceStep(minorPixels / zoom());
}

double CurveView::drawnGridStep() const
{
    double step = gridStep();
    while (step * zoom() < minorPixels / 2.0)  // a fixed step too fine to see: every tenth line
        step *= 10.0;
    return step;
}

void CurveView::updateSceneRect()
{
    // Room to pan: the content and the view plus 10^8 pixels every way, at this zoom (the scroll
    // bars count pixels in an int). Set only when the zoom changes, never during a pan: a new
    // scene rectangle re-rounds the view's offset, which would shift the picture by a fraction
    // of a pixel that a scroll does not repaint.
    const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
    const QRectF content = m_scene->contentRect();
    const QRectF around = content.isValid() ? content.united(visible) : visible;
    const double widest = std::max(around.width(), around.height()) * zoom();
    const double margin = std::clamp((2.0e9 - widest) / 2.0, 1e6, 1e8) / zoom();
    setSceneRect(around.adjusted(-margin, -margin, margin, margin));
}

void CurveView::applyZoom(double pixelsPerUnit, const QPointF& keepScenePoint, const QPoint& atViewport)
{
    pixelsPerUnit = std::clamp(pixelsPerUnit, minZoom, maxZoom);
    setTransform(QTransform::fromScale(pixelsPerUnit, pixelsPerUnit));
    updateSceneRect();
    // put keepScenePoint back under atViewport, to the nearest whole pixel (the view scrolls by
    // pixels): measured with the exact transform, not through QPoint-rounding mappings
    const QPointF off = viewportTransform().map(keepScenePoint) - QPointF(atViewport) - QPointF(0.5, 0.5);
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + qRound(off.x()));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + qRound(off.y()));
    zoomChangedInternally();
}

void CurveView::fitUntilUserNavigates()
{
    zoomToFit();
    m_autoFit = true;
}

void CurveView::zoomAt(const QPoint& viewportPos, double factor)
{
    m_autoFit = false;
    applyZoom(zoom() * factor, mapToScene(viewportPos), viewportPos);
}

void CurveView::zoomChangedInternally()
{
    m_scene->setPixelSize(1.0 / zoom());
    m_scene->setViewExtent(std::min(viewport()->width(), viewport()->height()) / zoom());
    m_scene->setGridStep(gridStep());
    emit zoomChanged(zoomPercent());
}

void CurveView::zoomIn()
{
    zoomAt(viewport()->rect().center(), 1.25);
}

void CurveView::zoomOut()
{
    zoomAt(viewport()->rect().center(), 0.8);
}

void CurveView::zoomToFit()
{
    QRectF content = m_scene->drawingRect();
    if (content.width() <= 0 && content.height() <= 0)  // a single point, or nothing (at the origin)
        content = QRectF(content.center() - QPointF(50, 50), QSizeF(100, 100));
    const QRectF r = content.adjusted(-0.05 * content.width(), -0.05 * content.height(), 0.05 * content.width(),
                                      0.05 * content.height());
    const QSize v = viewport()->size();
    const double z = std::min(v.width() / std::max(r.width(), 1e-12), v.height() / std::max(r.height(), 1e-12));
    setTransform(QTransform::fromScale(std::clamp(z, minZoom, maxZoom), std::clamp(z, minZoom, maxZoom)));
    updateSceneRect();
    centerOn(r.center());
    zoomChangedInternally();
}

void CurveView::actualSize()
{
    m_autoFit = false;
    const QPoint centre = viewport()->rect().center();
    applyZoom(actualSizeZoom(), mapToScene(centre), centre);
}

void CurveView::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0.0)
        zoomAt(event->position().toPoint(), std::pow(1.2, steps));
    event->accept();
}

void CurveView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && m_spaceHeld)) {
        m_panning = true;
        m_autoFit = false;
        m_panFrom = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QGraphicsView::mousePressEvent(event);
}

void CurveView::mouseMoveEvent(QMouseEvent* event)
{
    if (m_panning) {
        const QPoint now = event->position().toPoint();
        const QPoint d = now - m_panFrom;
        m_panFrom = now;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void CurveView::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_panning && (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
        m_panning = false;
        viewport()->setCursor(m_spaceHeld ? Qt::OpenHandCursor : Qt::ArrowCursor);
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

bool CurveView::event(QEvent* event)
{
    // during a drag the keyboard belongs to the drag: no shortcut (Undo, Delete, ...) may change
    // the document under it; Escape reaches the scene and cancels
    if (event->type() == QEvent::ShortcutOverride && m_scene->isDragging()) {
        event->accept();
        return true;
    }
    return QGraphicsView::event(event);
}

void CurveView::keyPressEvent(QKeyEvent* event)
{
    const bool plain = !(event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier));
    if (m_scene->tool() == CurveScene::Tool::Add && plain && startsCoordinates(event->text()) && !m_scene->isDragging()) {
        openCoordinateField(event->text());
        event->accept();
        return;
    }
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = true;
        viewport()->setCursor(Qt::OpenHandCursor);
        event->accept();
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

void CurveView::openCoordinateField(const QString& firstKey)
{
    if (!m_coordinates) {
        m_coordinates = new QLineEdit(viewport());
        m_coordinates->setObjectName(QStringLiteral("coordinateField"));
        m_coordinates->setPlaceholderText(tr("x, y   @dx, dy   r<angle"));
        m_coordinates->setMinimumWidth(220);
        m_coordinates->installEventFilter(this);
        connect(m_coordinates, &QLineEdit::returnPressed, this, &CurveView::placeTypedPoint);
        connect(m_coordinates, &QLineEdit::textEdited, this, [this] { m_coordinates->setStyleSheet({}); });
    }
    const Projection& seen = m_scene->projection();
    m_coordinates->setToolTip(tr("Enter places the point: %1, %2 (x, y, z for all three); @ for a step from the last point; "
                                 "distance<angle in degrees from the %1 axis; Esc closes")
                                  .arg(Projection::axisName(seen.horizontal()), Projection::axisName(seen.vertical())));
    m_coordinates->setText(firstKey);
    m_coordinates->adjustSize();
    // at the cursor, inside the view
    QPoint at = viewport()->mapFromGlobal(QCursor::pos()) + QPoint(12, 12);
    at.setX(std::clamp(at.x(), 0, std::max(0, viewport()->width() - m_coordinates->width())));
    at.setY(std::clamp(at.y(), 0, std::max(0, viewport()->height() - m_coordinates->height())));
    m_coordinates->move(at);
    m_coordinates->show();
    m_coordinates->setFocus();
}

void CurveView::placeTypedPoint()
{
    const ParsedCoordinates parsed = parseCoordinates(m_coordinates->text(), m_scene->projection(), m_scene->lastPlacedPoint());
    if (!parsed.point) {
        m_coordinates->setStyleSheet(QStringLiteral("QLineEdit { border: 2px solid #d02020; }"));
        emit m_scene->message(parsed.error.left(1).toUpper() + parsed.error.mid(1));
        return;
    }
    closeCoordinateField();
    m_scene->addTypedPoint(*parsed.point);
}

void CurveView::closeCoordinateField()
{
    if (!m_coordinates)
        return;
    m_coordinates->hide();
    m_coordinates->clear();
    setFocus();
}

bool CurveView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_coordinates && event->type() == QEvent::KeyPress &&
        static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        closeCoordinateField();
        return true;
    }
    if (watched == m_coordinates && event->type() == QEvent::FocusOut && m_coordinates->isVisible())
        QTimer::singleShot(0, this, [this] {
            if (m_coordinates && !m_coordinates->hasFocus())
                closeCoordinateField();  // clicking elsewhere abandons the typing
        });
    return QGraphicsView::eventFilter(watched, event);
}

void CurveView::keyReleaseEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = false;
        viewport()->setCursor(Qt::ArrowCursor);
        event->accept();
        return;
    }
    QGraphicsView::keyReleaseEvent(event);
}

void CurveView::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    if (m_autoFit) {
        zoomToFit();
    } else {
        updateSceneRect();
        m_scene->setViewExtent(std::min(viewport()->width(), viewport()->height()) / zoom());
    }
}

void CurveView::drawBackground(QPainter* painter, const QRectF& rect)
{
    if (!m_backdrop->paint(painter, rect))  // a drag's frames come from pictures of what stays
        paintBackground(painter, rect);
}

void CurveView::paintBackground(QPainter* painter, const QRectF& rect) const
{
    painter->fillRect(rect, Qt::white);
    if (!m_showGrid)
        return;
    painter->save();  // the items start from the view's hints (antialiased), not the grid's
    const double minor = drawnGridStep();
    const double major = minor * 10.0;  // as the labels (drawForeground)
    auto lines = [&](double step, const QColor& color) {
        QPen pen(color, 1.0);
        pen.setCosmetic(true);
        painter->setPen(pen);
        QVector<QLineF> v;
        for (double x = std::floor(rect.left() / step) * step; x <= rect.right(); x += step)
            v.append(QLineF(x, rect.top(), x, rect.bottom()));
        for (double y = std::floor(rect.top() / step) * step; y <= rect.bottom(); y += step)
            v.append(QLineF(rect.left(), y, rect.right(), y));
        painter->drawLines(v);
    };
    painter->setRenderHint(QPainter::Antialiasing, false);
    lines(minor, QColor(238, 238, 242));
    lines(major, QColor(210, 212, 222));
    QPen axes(QColor(150, 150, 170), 1.5);
    axes.setCosmetic(true);
    painter->setPen(axes);
    painter->drawLine(QLineF(0, rect.top(), 0, rect.bottom()));
    painter->drawLine(QLineF(rect.left(), 0, rect.right(), 0));
    painter->restore();
}

QFont CurveView::labelFont() const
{
    QFont font = this->font();
    font.setPointSizeF(7.5);
    return font;
}

void CurveView::scrollContentsBy(int dx, int dy)
{
    // A pan repaints the whole view rather than moving its pixels: the axis labels sit at the
    // viewport's edges, not in the scene, so moved pixels would smear them; and antialiased
    // pixels moved by whole pixels differ slightly from the same scene painted afresh.
    const ViewportUpdateMode mode = viewportUpdateMode();
    setViewportUpdateMode(FullViewportUpdate);
    QGraphicsView::scrollContentsBy(dx, dy);
    setViewportUpdateMode(mode);
}

void CurveView::drawForeground(QPainter* painter, const QRectF& rect)
{
    drawViewName(painter);
    if (!m_showGrid)
        return;
    // labels of the major lines, drawn in screen space so they keep their size; a label whose
    // line lies just outside `rect` may still reach into it, so the range is widened by a label
    const double major = drawnGridStep() * 10.0;
    painter->save();
    painter->resetTransform();
    const QFont font = labelFont();
    const QFontMetrics metrics(font);
    painter->setFont(font);
    painter->setPen(QColor(120, 120, 140));
    const QRect v = viewport()->rect();
    const double reach = (metrics.horizontalAdvance(QStringLiteral("-000000.000")) + metrics.height()) / zoom();
    for (double x = std::floor((rect.left() - reach) / major) * major; x <= rect.right(); x += major) {
        const QPoint p = mapFromScene(QPointF(x, 0));
        painter->drawText(QPoint(p.x() + 3, v.bottom() - 4), label(x, major));
    }
    for (double y = std::floor(rect.top() / major) * major; y <= rect.bottom() + reach; y += major) {
        const QPoint p = mapFromScene(QPointF(0, y));
        const QString text = label(-y, major);
        painter->drawText(QPoint(4, p.y() - 3), text);
    }
    painter->restore();
}

void CurveView::drawViewName(QPainter* painter) const
{
    if (m_activePane) {
        painter->save();
        painter->resetTransform();
        painter->setPen(QPen(activePaneColor, 2));
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(QRectF(viewport()->rect()).adjusted(1, 1, -1, -1));
        painter->restore();
    }
    // which view this is and which axes it shows, in the top right corner: "Front   x →  z ↑"
    const Projection& view = m_scene->projection();
    const QString text = tr("%1   %2 →  %3 ↑").arg(planeName(view.plane), Projection::axisName(view.horizontal()),
                                                   Projection::axisName(view.vertical()));
    painter->save();
    painter->resetTransform();
    painter->setFont(labelFont());
    painter->setPen(QColor(90, 90, 110));
    const QRect corner = viewport()->rect().adjusted(0, 4, -8, 0);
    painter->drawText(corner, Qt::AlignTop | Qt::AlignRight, text);
    painter->restore();
}

}  // namespace curves::view
