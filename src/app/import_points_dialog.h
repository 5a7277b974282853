#pragma once
// File ▸ Import ▸ Points…: a text file of numbers (CSV, TSV, columns parted by spaces) read as
// io/point_text.h detects it, every choice open to change — delimiter, decimal comma, header row,
// the columns of x, y, z and of a curve name, the units of the numbers, the kind and whether the
// curves close — with a live table of the first lines, a drawing of the points, and the lines
// that give no point listed with their numbers.

#include "io/point_text.h"
#include "model/project.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPlainTextEdit;
class QTableWidget;

namespace curves::app {

class PointsPreview;

class ImportPointsDialog final : public QDialog {
    Q_OBJECT

public:
    ImportPointsDialog(QString text, const QString& fileName, model::Units drawingUnits, QWidget* parent = nullptr);

    // The curves as the dialog's choices make them, in the drawing's units.
    [[nodiscard]] std::vector<model::CurveData> curves() const;
    [[nodiscard]] const io::ImportedPoints& points() const noexcept { return m_points; }

private:
    void reread();  // after any choice changes

    QString m_text;
    model::Units m_drawingUnits;
    io::TextTable m_table;
    io::ImportedPoints m_points;
    QComboBox* m_delimiter;
    QCheckBox* m_decimalComma;
    QCheckBox* m_header;
    QComboBox* m_x;
    QComboBox* m_y;
    QComboBox* m_z;
    QComboBox* m_curve;
    QComboBox* m_units;
    QComboBox* m_kind;
    QCheckBox* m_closed;
    QCheckBox* m_fit;
    QDoubleSpinBox* m_fitTolerance;
    QTableWidget* m_preview;
    PointsPreview* m_drawing;
    QLabel* m_summary;
    QPlainTextEdit* m_skipped;
    bool m_filling = false;
};

}  // namespace curves::app
