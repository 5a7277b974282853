#include "view/view_area.h"

#include "engine/view_orientation.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"
#include "view/space_view.h"

#include <QDataStream>
#include <QEvent>
#include <QResizeEvent>
#include <QIODevice>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace curves::view {

namespace {

constexpr quint32 stateMagic = 0x43564132;  // "CVA2"

// The first pane's share of a two-pane splitter (a half when it has no size yet).
double firstShare(const QSplitter* splitter)
{
    const QList<int> sizes = splitter ? splitter->sizes() : QList<int>();
    const int total = sizes.size() == 2 ? sizes[0] + sizes[1] : 0;
    return total > 0 ? double(sizes[0]) / total : 0.5;
}

}  // namespace

ViewArea::ViewArea(const model::Document& document, model::Editor& editor, model::Selection& selection, CurveScene* scene,
                   CurveView* canvas, QWidget* parent)
    : QWidget(parent), m_document(document), m_editor(editor), m_selection(selection), m_mainScene(scene), m_main(canvas)
{
    setObjectName(QStringLiteral("viewArea"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_main->setParent(this);
    layout->addWidget(m_main);
    watch(m_main);
    m_active = m_main;
}

ViewArea::~ViewArea() = default;

void ViewArea::watch(QWidget* pane)
{
    // the pane and what inside it takes the mouse: a canvas's viewport, the 3-D view's buttons
    pane->installEventFilter(this);
    for (QWidget* inside : pane->findChildren<QWidget*>())
        inside->installEventFilter(this);
}

bool ViewArea::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::FocusIn || event->type() == QEvent::Wheel) {
        for (auto* w = qobject_cast<QWidget*>(watched); w && w != this; w = w->parentWidget())
            if (w == m_main || w == m_front || w == m_right || w == m_space) {
                if (w != m_active)
                    setActive(w);
                break;
            }
    }
    return QWidget::eventFilter(watched, event);
}

void ViewArea::setActive(QWidget* pane)
{
    m_active = pane;
    const bool four = m_shown == Shown::Four;
    for (CurveView* canvas : canvases())
        canvas->setActivePane(four && canvas == pane);
    if (m_space)
        m_space->setActivePane(four && m_space == pane);
    emit activeChanged();
}

CurveView* ViewArea::activeCanvas() const
{
    return qobject_cast<CurveView*>(m_active);
}

SpaceView* ViewArea::activeSpaceView() const
{
    return m_active && m_active == m_space ? m_space : nullptr;
}

engine::StandardView ViewArea::activeStandardView() const
{
    const CurveView* canvas = activeCanvas();
    if (!canvas)
        return engine::StandardView::Iso;
    const Plane plane = canvas == m_main ? m_mainScene->projection().plane : canvas == m_front ? Plane::Front : Plane::Right;
    switch (plane) {
    case Plane::Top: return engine::StandardView::Top;
    case Plane::Front: return engine::StandardView::Front;
    case Plane::Right: return engine::StandardView::Right;
    }
    return engine::StandardView::Top;
}

std::vector<CurveView*> ViewArea::canvases() const
{
    std::vector<CurveView*> all{m_main};
    for (CurveView* side : {m_front, m_right})
        if (side)
            all.push_back(side);
    return all;
}

void ViewArea::forEachScene(const std::function<void(CurveScene&)>& apply) const
{
    for (CurveScene* scene : {m_mainScene, m_frontScene, m_rightScene})
        if (scene)
            apply(*scene);
}

void ViewArea::forEachCanvas(const std::function<void(CurveView&)>& apply) const
{
    for (CurveView* canvas : canvases())
        apply(*canvas);
}

CurveView* ViewArea::sidePane(Plane plane)
{
    CurveScene*& scene = plane == Plane::Front ? m_frontScene : m_rightScene;
    CurveView*& canvas = plane == Plane::Front ? m_front : m_right;
    if (canvas)
        return canvas;
    scene = new CurveScene(m_document, m_editor, m_selection, this);
    scene->setPlane(plane);
    canvas = new CurveView(scene, this);
    canvas->setObjectName(plane == Plane::Front ? QStringLiteral("frontCanvas") : QStringLiteral("rightCanvas"));
    watch(canvas);
    emit canvasCreated(scene, canvas);
    canvas->fitUntilUserNavigates();
    return canvas;
}

SpaceView* ViewArea::space()
{
    if (m_space)
        return m_space;
    m_space = new SpaceView(m_document, m_editor, m_selection, this);
    watch(m_space);
    emit spaceViewCreated(m_space);
    return m_space;
}

void ViewArea::show(Shown shown)
{
    const Shown before = m_shown;
    if (shown == before && m_active && m_active->isVisible())
        return;  // already so: nothing is rearranged, the focus stays where it is
    m_shown = shown;
    if (before == Shown::Four && shown != Shown::Four)
        dropSidePanes();
    switch (shown) {
    case Shown::Top:
    case Shown::Front:
    case Shown::Right:
        m_mainScene->setPlane(shown == Shown::Top ? Plane::Top : shown == Shown::Front ? Plane::Front : Plane::Right);
        arrangeSingle(m_main);
        setActive(m_main);
        break;
    case Shown::Space:
        arrangeSingle(space());
        setActive(m_space);
        break;
    case Shown::Four:
        m_mainScene->setPlane(Plane::Top);
        arrangeFour();
        setActive(before == Shown::Space ? static_cast<QWidget*>(m_space) : m_main);
        break;
    }
    if (shown != before)
        emit shownChanged(shown);
}

void ViewArea::dropSidePanes()
{
    // hidden, they would still follow every edit of the document: made again when next shown
    m_fractions = std::pair(firstShare(m_rows), firstShare(m_upper));
    for (CurveView** canvas : {&m_front, &m_right}) {
        (*canvas)->hide();
        (*canvas)->deleteLater();  // later: the pane may be handing out the event that brought us here
        *canvas = nullptr;
    }
    for (CurveScene** scene : {&m_frontScene, &m_rightScene}) {
        (*scene)->deleteLater();
        *scene = nullptr;
    }
}

void ViewArea::arrangeSingle(QWidget* pane)
{
    for (QWidget* w : {static_cast<QWidget*>(m_main), static_cast<QWidget*>(m_front), static_cast<QWidget*>(m_right),
                       static_cast<QWidget*>(m_space)})
        if (w && w != pane) {
            w->hide();
            w->setParent(this);  // out of the splitters, kept for later
        }
    if (m_rows)
        m_rows->hide();
    pane->setParent(this);
    layout()->addWidget(pane);
    pane->show();
}

void ViewArea::arrangeFour()
{
    CurveView* front = sidePane(Plane::Front);
    CurveView* right = sidePane(Plane::Right);
    SpaceView* space3d = space();
    const bool first = m_rows == nullptr;
    if (first) {
        m_rows = new QSplitter(Qt::Vertical, this);
        m_rows->setObjectName(QStringLiteral("fourViews"));
        m_upper = new QSplitter(Qt::Horizontal, m_rows);
        m_lower = new QSplitter(Qt::Horizontal, m_rows);
        for (QSplitter* s : {m_rows, m_upper, m_lower})
            s->setChildrenCollapsible(false);
        // the two rows' divisions move together, as the cross of CAD programs' four views
        connect(m_upper, &QSplitter::splitterMoved, this, [this] {
            m_fractions.reset();
            m_lower->setSizes(m_upper->sizes());
        });
        connect(m_lower, &QSplitter::splitterMoved, this, [this] {
            m_fractions.reset();
            m_upper->setSizes(m_lower->sizes());
        });
        connect(m_rows, &QSplitter::splitterMoved, this, [this] { m_fractions.reset(); });
        layout()->addWidget(m_rows);
    }
    m_upper->insertWidget(0, m_main);
    m_upper->insertWidget(1, space3d);
    m_lower->insertWidget(0, front);
    m_lower->insertWidget(1, right);
    for (QWidget* w : {static_cast<QWidget*>(m_main), static_cast<QWidget*>(front), static_cast<QWidget*>(right),
                       static_cast<QWidget*>(space3d)})
        w->show();
    m_rows->show();
    // the divisions as they were (a splitter forgets the sizes of panes taken out of it), or halves
    if (!m_fractions && !first)
        return;
    if (!m_fractions)
        m_fractions = std::pair(0.5, 0.5);
    applyFractions();
    QTimer::singleShot(0, this, &ViewArea::applyFractions);  // again once the splitters are laid out
}

void ViewArea::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    applyFractions();
}

void ViewArea::applyFractions()
{
    if (!m_fractions || !m_rows || m_shown != Shown::Four)
        return;
    auto split = [](QSplitter* s, double fraction, int total) {
        const int first = int(std::lround(fraction * total));
        s->setSizes({first, std::max(total - first, 1)});
    };
    const int handle = m_rows->handleWidth();
    split(m_rows, m_fractions->first, std::max(height() - handle, 2));
    split(m_upper, m_fractions->second, std::max(width() - handle, 2));
    split(m_lower, m_fractions->second, std::max(width() - handle, 2));
}

QByteArray ViewArea::saveState() const
{
    QByteArray state;
    QDataStream out(&state, QIODevice::WriteOnly);
    out.setVersion(QDataStream::Qt_6_0);
    out << stateMagic << qint32(m_shown);
    // the divisions as shown, or as they will be shown again
    const auto shown = std::pair(firstShare(m_rows), firstShare(m_upper));
    const auto fractions = m_shown == Shown::Four && isVisible() ? shown : m_fractions.value_or(shown);
    out << fractions.first << fractions.second;
    const bool hasCamera = m_space != nullptr;
    out << hasCamera;
    if (hasCamera) {
        const SpaceCamera& c = m_space->camera();
        out << c.azimuth << c.elevation << c.perspective;
    }
    return state;
}

bool ViewArea::restoreState(const QByteArray& state)
{
    QDataStream in(state);
    in.setVersion(QDataStream::Qt_6_0);
    quint32 magic = 0;
    qint32 shown = 0;
    double rows = 0.5, columns = 0.5;
    bool hasCamera = false;
    in >> magic >> shown >> rows >> columns >> hasCamera;
    const auto fraction = [](double f) { return f > 0.02 && f < 0.98; };  // NaN fails too
    if (in.status() != QDataStream::Ok || magic != stateMagic || shown < 0 || shown > qint32(Shown::Four) ||
        !fraction(rows) || !fraction(columns))
        return false;
    SpaceCamera camera;
    if (hasCamera) {
        in >> camera.azimuth >> camera.elevation >> camera.perspective;
        if (in.status() != QDataStream::Ok || !std::isfinite(camera.azimuth) || !std::isfinite(camera.elevation))
            return false;
    }
    m_fractions = std::pair(rows, columns);  // Four Views' divisions, now or when next shown
    show(Shown(shown));
    applyFractions();
    if (hasCamera) {
        SpaceView* s = space();
        SpaceCamera c = s->camera();
        c.azimuth = camera.azimuth;
        c.elevation = camera.elevation;
        c.perspective = camera.perspective;
        s->setCamera(c);
        s->fitUntilUserNavigates();  // the angles are kept; the extent is the next drawing's
    }
    return true;
}

}  // namespace curves::view
