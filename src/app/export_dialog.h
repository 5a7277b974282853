#pragma once
// File > Export (its form is ui/export_dialog.ui): the target file and its format (SVG, PDF, PNG,
// DXF), which curves (all, visible, the current one), whether to draw the control points, and
// for PDF the page, orientation, scale (1:1 or fit) and margins, for PNG the resolution or width
// and background; and the view (top, front, right, isometric; the canvas's by default, DXF always
// 3-D). It says which curves are left out or approximated, and remembers its choices.

#include "io/drawing.h"
#include "model/document.h"

#include <QDialog>

#include <memory>

class QButtonGroup;

namespace Ui {
class ExportDialog;
}

namespace curves::app {

class ExportDialog final : public QDialog {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ExportDialog)

public:
    ExportDialog(const model::Document& document, model::CurveId current, const QString& suggestedPath,
                 engine::StandardView view = engine::StandardView::Top, QWidget* parent = nullptr);
    ~ExportDialog() override;

    [[nodiscard]] QString path() const;
    [[nodiscard]] io::ExportOptions options() const;
    void setPath(const QString& path);  // also picks the format from the extension

    void accept() override;  // remembers the choices

private:
    void restoreChoices(const QString& suggestedPath);
    void browse();
    void formatChanged();
    void updateNotes();

    const model::Document& m_document;
    model::CurveId m_current;
    std::unique_ptr<Ui::ExportDialog> m_ui;
    QButtonGroup* m_which;
};

}  // namespace curves::app
