#include "app/panels/equations_panel.h"

#include "engine/chapter_system.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QScrollBar>
#include <QTextBrowser>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace curves::app {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("EquationsPanel", text);
}

// Matrix entries as a reader wants them: 0, 1, -4, 0.6667, 12.5
QString entry(double v)
{
    if (v == 0.0)
        return QStringLiteral("0");
    if (v == std::round(v) && std::abs(v) < 1e9)
        return QString::number(qint64(v));
    return QString::number(v, 'g', 5);
}

QString formName(engine::SystemForm form)
{
    switch (form) {
    case engine::SystemForm::Vandermonde: return tr("Vandermonde (14.1)");
    case engine::SystemForm::GlobalCubic: return tr("Cubics in x, 4 unknowns a segment (14.2)");
    case engine::SystemForm::ParameterizedCubic: return tr("Parameterized, 3 unknowns a segment (14.3)");
    case engine::SystemForm::HermiteBasis: return tr("Hermite basis per segment (14.5)");
    case engine::SystemForm::HobbyAngles: return tr("Hobby's angles, one unknown a point");
    }
    return {};
}

}  // namespace

EquationsPanel::EquationsPanel(const model::Document& document, const model::Selection& selection, QWidget* parent)
    : QWidget(parent), m_document(document), m_selection(selection), m_form(new QComboBox(this)),
      m_browser(new QTextBrowser(this)), m_timer(new QTimer(this))
{
    m_browser->setObjectName(QStringLiteral("equations"));
    m_browser->setOpenLinks(false);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_form);
    layout->addWidget(m_browser);
    m_timer->setSingleShot(true);
    m_timer->setInterval(40);  // coalesce the moves of a drag into one refresh a frame or so
    connect(m_timer, &QTimer::timeout, this, &EquationsPanel::refresh);
    auto later = [this](model::CurveId id) {
        if (id == m_selection.currentCurve())
            m_timer->start();
    };
    connect(&document, &model::Document::geometryChanged, this, later);
    connect(&document, &model::Document::curveChanged, this, later);
    connect(&document, &model::Document::modelReset, m_timer, qOverload<>(&QTimer::start));
    connect(&selection, &model::Selection::currentCurveChanged, m_timer, qOverload<>(&QTimer::start));
    connect(m_form, &QComboBox::activated, this, &EquationsPanel::refresh);
    refresh();
}

QString EquationsPanel::html(const engine::CurveSpec& spec, int formIndex)
{
    const std::vector<engine::SystemForm> forms = engine::chapterForms(spec.kind);
    const engine::SystemForm form = forms[std::size_t(std::clamp(formIndex, 0, int(forms.size()) - 1))];
    const int segments = engine::segmentCountFor(spec);
    if (segments > maxSegments)
        return tr("<p>This curve has %1 segments. The system is shown for curves of up to %2 segments; "
                  "the engine solves larger ones in O(n) without forming it.</p>").arg(segments).arg(maxSegments);
    const auto system = engine::chapterSystem(spec, form, maxSegments);
    if (!system)
        return tr("<p>The curve cannot be solved yet, so it has no system to show.</p>");
    const Eigen::MatrixXd a = engine::solveDense(*system);
    QString h = QStringLiteral("<p><b>%1</b></p><p>M a = y, one row per condition:</p>").arg(QString::fromStdString(system->title).toHtmlEscaped());
    h += QStringLiteral("<table cellspacing='0' cellpadding='2' style='font-family: monospace; font-size: small'>");
    h += QStringLiteral("<tr><th></th>");
    for (const std::string& u : system->unknowns)
        h += QStringLiteral("<th style='color:#555'>%1</th>").arg(QString::fromStdString(u));
    h += QStringLiteral("<th></th>");
    for (const std::string& c : system->columns)
        h += QStringLiteral("<th style='color:#555'><i>%1</i></th>").arg(QString::fromStdString(c));
    h += QStringLiteral("</tr>");
    for (Eigen::Index r = 0; r < system->matrix.rows(); ++r) {
        h += QStringLiteral("<tr><td style='color:#1f5fa0; padding-right:8px'>%1</td>")
                 .arg(QString::fromStdString(system->rowLabels[std::size_t(r)]).toHtmlEscaped());
        for (Eigen::Index c = 0; c < system->matrix.cols(); ++c) {
            const double v = system->matrix(r, c);
            h += QStringLiteral("<td align='right' style='color:%2'>%1</td>").arg(entry(v), v == 0.0 ? QStringLiteral("#bbb") : QStringLiteral("#000"));
        }
        h += QStringLiteral("<td>&nbsp;=&nbsp;</td>");
        for (Eigen::Index c = 0; c < system->rhs.cols(); ++c)
            h += QStringLiteral("<td align='right'>%1</td>").arg(entry(system->rhs(r, c)));
        h += QStringLiteral("</tr>");
    }
    h += QStringLiteral("</table><p>Solved coefficients a = M<sup>-1</sup> y:</p><table cellspacing='0' cellpadding='2' style='font-family: monospace; font-size: small'>");
    for (Eigen::Index r = 0; r < a.rows(); ++r) {
        h += QStringLiteral("<tr><td style='color:#555'>%1</td>").arg(QString::fromStdString(system->unknowns[std::size_t(r)]));
        for (Eigen::Index c = 0; c < a.cols(); ++c)
            h += QStringLiteral("<td align='right'>%1</td>").arg(QString::number(a(r, c), 'g', 7));
        h += QStringLiteral("</tr>");
    }
    return h + QStringLiteral("</table>");
}

void EquationsPanel::refresh()
{
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    if (!c) {
        m_form->clear();
        m_browser->setHtml(tr("<p>No curve is selected.</p>"));
        return;
    }
    const std::vector<engine::SystemForm> forms = engine::chapterForms(c->spec.kind);
    const int keep = m_form->count() == int(forms.size()) ? m_form->currentIndex() : 0;
    m_form->blockSignals(true);
    m_form->clear();
    for (engine::SystemForm f : forms)
        m_form->addItem(formName(f));
    m_form->setCurrentIndex(std::max(keep, 0));
    m_form->setEnabled(forms.size() > 1);
    m_form->blockSignals(false);
    const int scroll = m_browser->verticalScrollBar() ? m_browser->verticalScrollBar()->value() : 0;
    m_browser->setHtml(html(c->spec, m_form->currentIndex()));
    m_browser->verticalScrollBar()->setValue(scroll);
}

}  // namespace curves::app
