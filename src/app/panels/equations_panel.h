#pragma once
// The Equations dock: the chapter's linear system M a = y for the current curve, from the engine,
// as a labelled matrix with the right-hand side and the solved coefficients beside it (for up to
// 12 segments; a note otherwise). It follows every edit, so a student can watch the system change.

#include "model/document.h"
#include "model/selection.h"

#include <QWidget>

class QComboBox;
class QTextBrowser;
class QTimer;

namespace curves::app {

class EquationsPanel final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(EquationsPanel)

public:
    EquationsPanel(const model::Document& document, const model::Selection& selection, QWidget* parent = nullptr);
    [[nodiscard]] QTextBrowser* browser() const noexcept { return m_browser; }
    [[nodiscard]] QComboBox* formBox() const noexcept { return m_form; }
    static constexpr int maxSegments = 12;

    // The HTML the panel shows for a spec (public for tests).
    [[nodiscard]] static QString html(const engine::CurveSpec& spec, int formIndex);

private:
    void refresh();

    const model::Document& m_document;
    const model::Selection& m_selection;
    QComboBox* m_form;
    QTextBrowser* m_browser;
    QTimer* m_timer;
};

}  // namespace curves::app
