#pragma once
// File > Export: the target file and its format (SVG, PDF, PNG, DXF), which curves (all,
// visible, the current one), whether to draw the control points, and for PDF the page,
// orientation, scale (1:1 or fit) and margins, for PNG the resolution or width and background.
// It says which curves are left out or approximated, and remembers its choices.

#include "io/drawing.h"
#include "model/document.h"

#include <QDialog>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QGroupBox;

namespace curves::app {

class ExportDialog final : public QDialog {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ExportDialog)

public:
    ExportDialog(const model::Document& document, model::CurveId current, const QString& suggestedPath,
                 QWidget* parent = nullptr);

    [[nodiscard]] QString path() const;
    [[nodiscard]] io::ExportOptions options() const;
    void setPath(const QString& path);  // also picks the format from the extension

    void accept() override;  // remembers the choices

private:
    void browse();
    void formatChanged();
    void updateNotes();

    const model::Document& m_document;
    model::CurveId m_current;
    QLineEdit* m_path;
    QComboBox* m_format;
    QButtonGroup* m_which;
    QCheckBox* m_controlPoints;
    QGroupBox* m_pdf;
    QComboBox* m_page;
    QCheckBox* m_landscape;
    QCheckBox* m_fit;
    QDoubleSpinBox* m_margin;
    QGroupBox* m_png;
    QDoubleSpinBox* m_dpi;
    QSpinBox* m_width;
    QCheckBox* m_transparent;
    QLabel* m_notes;
};

}  // namespace curves::app
