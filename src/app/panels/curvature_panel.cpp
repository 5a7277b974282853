#include "app/panels/curvature_panel.h"

#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace curves::app {

namespace {

const QColor kappaColor(31, 119, 180);
const QColor tauColor(214, 39, 40);
const QColor jointColor(150, 150, 160);
const QColor cursorColor(255, 127, 14);

QString number(double v)
{
    return QString::number(v, 'g', 5);
}

// The largest |tau| where the curve bends (torsion runs away where it straightens).
double torsionRange(const engine::CurvatureProfile& p)
{
    double kMax = 0.0, tMax = 0.0;
    for (const auto& s : p.samples)
        kMax = std::max(kMax, std::abs(s.kappa));
    for (const auto& s : p.samples)
        if (std::abs(s.kappa) >= 0.25 * kMax)
            tMax = std::max(tMax, std::abs(s.tau));
    return tMax;
}

}  // namespace

CurvaturePanel::CurvaturePanel(const model::Document& document, const model::Selection& selection, QWidget* parent)
    : QWidget(parent), m_document(document), m_selection(selection), m_graph(new CurvatureGraph(this)),
      m_readout(new QLabel(this)), m_timer(new QTimer(this))
{
    m_readout->setObjectName(QStringLiteral("curvatureReadout"));
    m_readout->setWordWrap(true);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_graph, 1);
    layout->addWidget(m_readout);
    m_timer->setSingleShot(true);
    m_timer->setInterval(40);  // a drag's moves coalesce into a refresh a frame or so
    connect(m_timer, &QTimer::timeout, this, &CurvaturePanel::refresh);
    auto later = [this](model::CurveId id) {
        if (id == m_selection.currentCurve() && m_active)
            m_timer->start();
    };
    connect(&document, &model::Document::geometryChanged, this, later);
    connect(&document, &model::Document::curveChanged, this, later);
    connect(&document, &model::Document::documentPropertiesChanged, this, [this] { m_timer->start(); });
    connect(&document, &model::Document::modelReset, m_timer, qOverload<>(&QTimer::start));
    connect(&selection, &model::Selection::currentCurveChanged, m_timer, qOverload<>(&QTimer::start));
    connect(m_graph, &CurvatureGraph::hovered, this, [this](double s) {
        if (m_profile.samples.empty())
            return;
        const engine::ProfilePlace place = engine::placeAtLength(m_profile, s);
        emit placeHovered(m_selection.currentCurve(), place.segment, place.t);
    });
    connect(m_graph, &CurvatureGraph::left, this, &CurvaturePanel::hoverLeft);
    refresh();
}

void CurvaturePanel::setActive(bool active)
{
    m_active = active;
    refresh();
}

void CurvaturePanel::refresh()
{
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    const engine::PiecewiseCurve* curve = c ? m_document.solved(c->id) : nullptr;
    m_profile = curve && m_active ? engine::curvatureProfile(*curve) : engine::CurvatureProfile{};
    const QString unit = model::unitsName(m_document.project().units);
    m_graph->setProfile(&m_profile, unit);
    m_readout->setText(readout());
}

QString CurvaturePanel::readout() const
{
    if (m_profile.samples.empty())
        return m_document.curve(m_selection.currentCurve()) ? tr("The curve cannot be solved, or has no segment.") : tr("No curve is selected.");
    const QString unit = model::unitsName(m_document.project().units);
    const auto& lo = m_profile.samples[std::size_t(m_profile.minimum)];
    const auto& hi = m_profile.samples[std::size_t(m_profile.maximum)];
    QString text = tr("κ from %1 (at s = %2) to %3 /%4 (at s = %5); length %6 %4")
                       .arg(number(lo.kappa), number(lo.s), number(hi.kappa), unit, number(hi.s), number(m_profile.length));
    if (m_profile.spatial)
        text += tr("; |τ| up to %1 /%2 where it bends").arg(number(torsionRange(m_profile)), unit);
    return text;
}

void CurvaturePanel::showPlace(std::optional<engine::ProfilePlace> place)
{
    m_graph->setCursorLength(place && !m_profile.samples.empty()
                                 ? std::optional<double>(engine::lengthAtPlace(m_profile, place->segment, place->t))
                                 : std::nullopt);
}

// --- the graph ------------------------------------------------------------------------------

CurvatureGraph::CurvatureGraph(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("curvatureGraph"));
    setMouseTracking(true);
    setMinimumHeight(120);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void CurvatureGraph::setProfile(const engine::CurvatureProfile* profile, const QString& unit)
{
    m_profile = profile;
    m_unit = unit;
    update();
}

void CurvatureGraph::setCursorLength(std::optional<double> s)
{
    if (s == m_cursor)
        return;
    m_cursor = s;
    update();
}

QRectF CurvatureGraph::plotRect() const
{
    return QRectF(rect()).adjusted(56, 22, -12, -26);
}

double CurvatureGraph::lengthAt(double x) const
{
    const QRectF r = plotRect();
    const double length = m_profile ? m_profile->length : 0.0;
    return std::clamp((x - r.left()) / r.width(), 0.0, 1.0) * length;
}

double CurvatureGraph::xAt(double s) const
{
    const QRectF r = plotRect();
    const double length = m_profile && m_profile->length > 0.0 ? m_profile->length : 1.0;
    return r.left() + s / length * r.width();
}

void CurvatureGraph::mouseMoveEvent(QMouseEvent* event)
{
    if (!m_profile || m_profile->samples.empty() || !plotRect().adjusted(-4, -20, 4, 20).contains(event->position())) {
        if (m_cursor)
            emit left();
        setCursorLength(std::nullopt);
        return;
    }
    const double s = lengthAt(event->position().x());
    setCursorLength(s);
    emit hovered(s);
}

void CurvatureGraph::leaveEvent(QEvent* event)
{
    QWidget::leaveEvent(event);
    setCursorLength(std::nullopt);
    emit left();
}

void CurvatureGraph::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
    painter.setRenderHint(QPainter::Antialiasing);
    const QRectF r = plotRect();
    painter.setPen(palette().color(QPalette::Mid));
    painter.drawRect(r);
    if (!m_profile || m_profile->samples.empty()) {
        painter.setPen(palette().color(QPalette::PlaceholderText));
        painter.drawText(r, Qt::AlignCenter, tr("Select a curve to see its curvature"));
        return;
    }
    const auto& samples = m_profile->samples;
    double lo = 0.0, hi = 0.0;  // the zero line always shows
    for (const auto& s : samples) {
        lo = std::min(lo, s.kappa);
        hi = std::max(hi, s.kappa);
    }
    if (!(hi > lo))
        hi = lo + 1.0;
    const double pad = 0.06 * (hi - lo);
    lo -= pad;
    hi += pad;
    const auto yOf = [&](double kappa) { return r.bottom() - (kappa - lo) / (hi - lo) * r.height(); };
    // joints, zero line, axes' labels
    QPen joint(jointColor, 1, Qt::DashLine);
    painter.setPen(joint);
    for (double s : m_profile->joints)
        painter.drawLine(QPointF(xAt(s), r.top()), QPointF(xAt(s), r.bottom()));
    painter.setPen(QPen(palette().color(QPalette::Mid), 1));
    painter.drawLine(QPointF(r.left(), yOf(0.0)), QPointF(r.right(), yOf(0.0)));
    painter.setPen(palette().color(QPalette::Text));
    const QFontMetricsF metrics(font());
    painter.drawText(QRectF(0, r.top() - 4, r.left() - 4, 16), Qt::AlignRight, number(hi - pad));
    painter.drawText(QRectF(0, r.bottom() - 12, r.left() - 4, 16), Qt::AlignRight, number(lo + pad));
    painter.drawText(QRectF(0, yOf(0.0) - 8, r.left() - 4, 16), Qt::AlignRight, QStringLiteral("0"));
    painter.drawText(QRectF(r.left(), r.bottom() + 4, r.width(), 18), Qt::AlignLeft, QStringLiteral("0"));
    painter.drawText(QRectF(r.left(), r.bottom() + 4, r.width(), 18), Qt::AlignRight,
                     tr("s = %1 %2").arg(number(m_profile->length), m_unit));
    painter.setPen(kappaColor);
    painter.drawText(QRectF(r.left(), 2, r.width(), 18), Qt::AlignLeft, tr("κ (1/%1)").arg(m_unit));
    // kappa
    QPainterPath kappa;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const QPointF p(xAt(samples[i].s), yOf(samples[i].kappa));
        i == 0 ? kappa.moveTo(p) : kappa.lineTo(p);
    }
    painter.setPen(QPen(kappaColor, 1.6));
    painter.drawPath(kappa);
    // tau, scaled to its own range where the curve bends, clipped
    if (m_profile->spatial) {
        const double range = torsionRange(*m_profile);
        if (range > 0.0) {
            painter.save();
            painter.setClipRect(r);
            QPainterPath tau;
            const double mid = r.center().y(), half = 0.45 * r.height();
            for (std::size_t i = 0; i < samples.size(); ++i) {
                const QPointF p(xAt(samples[i].s), mid - std::clamp(samples[i].tau / range, -1.2, 1.2) * half);
                i == 0 ? tau.moveTo(p) : tau.lineTo(p);
            }
            painter.setPen(QPen(tauColor, 1.2, Qt::DashLine));
            painter.drawPath(tau);
            painter.restore();
            painter.setPen(tauColor);
            painter.drawText(QRectF(r.left(), 2, r.width(), 18), Qt::AlignRight,
                             tr("τ dashed, ±%1 /%2 full height").arg(number(range / 0.45 * 0.5), m_unit));
        }
    }
    // extremes and the cursor
    for (int index : {m_profile->minimum, m_profile->maximum}) {
        const auto& s = samples[std::size_t(index)];
        painter.setPen(QPen(kappaColor, 1.2));
        painter.setBrush(palette().base());
        painter.drawEllipse(QPointF(xAt(s.s), yOf(s.kappa)), 3.5, 3.5);
    }
    if (m_cursor) {
        const double x = xAt(*m_cursor);
        painter.setPen(QPen(cursorColor, 1.5));
        painter.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        const engine::ProfilePlace place = engine::placeAtLength(*m_profile, *m_cursor);
        // the value at the cursor, from the nearest sample
        const auto near = std::min_element(samples.begin(), samples.end(), [&](const auto& a, const auto& b) {
            return std::abs(a.s - *m_cursor) < std::abs(b.s - *m_cursor);
        });
        const QString label = tr("s %1, κ %2 (segment %3)").arg(number(*m_cursor), number(near->kappa)).arg(place.segment);
        const double w = metrics.horizontalAdvance(label) + 8;
        const double left = std::min(x + 6, r.right() - w);
        painter.fillRect(QRectF(left, r.top() + 2, w, 18), QColor(255, 255, 255, 220));
        painter.drawText(QRectF(left + 4, r.top() + 2, w, 18), Qt::AlignLeft | Qt::AlignVCenter, label);
    }
}

}  // namespace curves::app
