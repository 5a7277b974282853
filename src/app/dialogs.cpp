#include "app/dialogs.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QMainWindow>
#include <QMessageBox>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace curves::app {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("Dialogs", text);
}

void showText(QWidget* parent, const QString& title, const QString& markdownOrHtml, bool markdown)
{
    QDialog dialog(parent);
    dialog.setWindowTitle(title);
    dialog.resize(720, 560);
    auto* browser = new QTextBrowser(&dialog);
    browser->setOpenExternalLinks(true);
    if (markdown)
        browser->setMarkdown(markdownOrHtml);
    else
        browser->setHtml(markdownOrHtml);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* layout = new QVBoxLayout(&dialog);
    layout->addWidget(browser);
    layout->addWidget(buttons);
    dialog.exec();
}

}  // namespace

void showAbout(QWidget* parent)
{
    QMessageBox::about(parent, tr("About Curve Designer"),
                       tr("<h3>Curve Designer %1</h3><p>Design spline curves by hand: interpolating polynomials, "
                          "function and natural cubic splines, Hermite, Catmull-Rom and cardinal splines, "
                          "Bézier curves and B-splines, all drawn as exact cubic Bézier pieces.</p>"
                          "<p>Built with Qt %2 and Eigen.</p>")
                           .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion())));
}

void showShortcuts(QMainWindow* window)
{
    QString html = tr("<h3>Keyboard shortcuts</h3><table cellpadding='3'>");
    const QList<QAction*> actions = window->findChildren<QAction*>();
    QStringList rows;
    for (const QAction* a : actions) {
        if (a->shortcuts().isEmpty() || a->text().isEmpty())
            continue;
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        rows << QStringLiteral("<tr><td>%1</td><td><b>%2</b></td></tr>").arg(QString(a->text()).remove(QLatin1Char('&')), keys.join(tr(" or ")));
    }
    rows.sort();
    html += rows.join(QString());
    html += tr("<tr><td>Nudge selected points by a grid step (Shift: ten)</td><td><b>Arrow keys</b></td></tr>"
               "<tr><td>Cancel a drag, clear the selection</td><td><b>Esc</b></td></tr>"
               "<tr><td>Pan</td><td><b>Middle drag</b> or <b>Space + drag</b></td></tr>"
               "<tr><td>Zoom about the cursor</td><td><b>Wheel</b></td></tr>"
               "<tr><td>Insert a point on a curve</td><td><b>Double-click</b></td></tr>"
               "<tr><td>Extend the selection</td><td><b>Shift</b> or <b>Ctrl + click</b></td></tr>"
               "<tr><td>Suspend snapping while dragging</td><td><b>Alt</b></td></tr>"
               "<tr><td>3-D view: orbit</td><td><b>Drag</b> or <b>middle drag</b> on empty space</td></tr>"
               "<tr><td>3-D view: pan</td><td><b>Shift + drag</b></td></tr>"
               "<tr><td>3-D view: move points in the plane facing you</td><td><b>Drag a point</b></td></tr></table>");
    showText(window, tr("Keyboard Shortcuts"), html, false);
}

void showFileFormat(QWidget* parent)
{
    QFile f(QStringLiteral(":/docs/file-format.md"));
    const QString text = f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : tr("The file format description is missing.");
    showText(parent, tr("The Project File Format"), text, true);
}

}  // namespace curves::app
