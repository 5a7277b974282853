#include "app/import_points_dialog.h"

#include "engine/fit.h"

#include "engine/curve_kind.h"
#include "model/kind_names.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace curves::app {

// The imported points drawn as polylines, fitted to the widget: how the data looks before the
// curve is solved through it.
class PointsPreview final : public QWidget {
public:
    explicit PointsPreview(QWidget* parent = nullptr) : QWidget(parent) { setMinimumSize(260, 200); }
    void setPoints(const io::ImportedPoints* points)
    {
        m_points = points;
        update();
    }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter painter(this);
        painter.fillRect(rect(), Qt::white);
        painter.setPen(QColor(200, 200, 210));
        painter.drawRect(rect().adjusted(0, 0, -1, -1));
        if (!m_points || m_points->pointCount == 0)
            return;
        double left = INFINITY, right = -INFINITY, bottom = INFINITY, top = -INFINITY;  // QRectF::united skips empty rectangles
        for (const auto& c : m_points->curves)
            for (const engine::Vec3& p : c.points) {
                left = std::min(left, p.x());
                right = std::max(right, p.x());
                bottom = std::min(bottom, p.y());
                top = std::max(top, p.y());
            }
        const QRectF box(QPointF(left, bottom), QPointF(right, top));
        const double extent = std::max({box.width(), box.height(), 1e-300});
        const double scale = std::min((width() - 20) / std::max(box.width(), extent * 1e-3), (height() - 20) / std::max(box.height(), extent * 1e-3));
        const auto at = [&](const engine::Vec3& p) {
            return QPointF(width() / 2.0 + (p.x() - box.center().x()) * scale, height() / 2.0 - (p.y() - box.center().y()) * scale);
        };
        painter.setRenderHint(QPainter::Antialiasing);
        for (std::size_t i = 0; i < m_points->curves.size(); ++i) {
            const auto& points = m_points->curves[i].points;
            QPainterPath path;
            path.moveTo(at(points.front()));
            for (const engine::Vec3& p : points)
                path.lineTo(at(p));
            painter.setPen(QPen(model::paletteColor(int(i)), 1.2));
            painter.drawPath(path);
            if (points.size() <= 2000)  // the points themselves, while they can be told apart
                for (const engine::Vec3& p : points)
                    painter.drawEllipse(at(p), 1.8, 1.8);
        }
    }

private:
    const io::ImportedPoints* m_points = nullptr;
};

namespace {

constexpr int previewRows = 200;

}  // namespace

ImportPointsDialog::ImportPointsDialog(QString text, const QString& fileName, model::Units drawingUnits, QWidget* parent)
    : QDialog(parent), m_text(std::move(text)), m_drawingUnits(drawingUnits)
{
    setObjectName(QStringLiteral("importPointsDialog"));
    setWindowTitle(tr("Import Points — %1").arg(fileName));
    const auto combo = [this](const char* name) {
        auto* c = new QComboBox(this);
        c->setObjectName(QLatin1String(name));
        return c;
    };
    m_delimiter = combo("delimiter");
    m_delimiter->addItem(tr("Comma"), int(io::TextLayout::Delimiter::Comma));
    m_delimiter->addItem(tr("Semicolon"), int(io::TextLayout::Delimiter::Semicolon));
    m_delimiter->addItem(tr("Tab"), int(io::TextLayout::Delimiter::Tab));
    m_delimiter->addItem(tr("Spaces"), int(io::TextLayout::Delimiter::Spaces));
    m_decimalComma = new QCheckBox(tr("Decimal comma (1,5 is one and a half)"), this);
    m_decimalComma->setObjectName(QStringLiteral("decimalComma"));
    m_header = new QCheckBox(tr("The first line names the columns"), this);
    m_header->setObjectName(QStringLiteral("header"));
    m_x = combo("xColumn");
    m_y = combo("yColumn");
    m_z = combo("zColumn");
    m_curve = combo("curveColumn");
    m_units = combo("units");
    for (model::Units u : {model::Units::Millimetres, model::Units::Inches, model::Units::Pixels})
        m_units->addItem(model::unitsName(u), int(u));
    m_units->setCurrentIndex(m_units->findData(int(drawingUnits)));
    m_kind = combo("kind");
    for (engine::CurveKind k : engine::allCurveKinds)
        m_kind->addItem(model::kindDisplayName(k), int(k));
    m_kind->setCurrentIndex(m_kind->findData(int(engine::CurveKind::CatmullRom)));
    m_closed = new QCheckBox(tr("Closed"), this);
    m_closed->setObjectName(QStringLiteral("closed"));
    m_fit = new QCheckBox(tr("Fit within"), this);
    m_fit->setObjectName(QStringLiteral("fitOnImport"));
    m_fit->setToolTip(tr("Replace each curve's points by few control points within the tolerance: a Bézier curve with "
                         "corners, or a B-spline when that is the kind chosen (Curve ▸ Fit… does it later)"));
    m_fitTolerance = new QDoubleSpinBox(this);
    m_fitTolerance->setObjectName(QStringLiteral("fitTolerance"));
    m_fitTolerance->setDecimals(6);
    m_fitTolerance->setRange(1e-6, 1e6);
    m_fitTolerance->setValue(0.01);
    m_fitTolerance->setSuffix(QLatin1Char(' ') + model::unitsName(drawingUnits));
    m_fitTolerance->setEnabled(false);
    connect(m_fit, &QCheckBox::toggled, m_fitTolerance, &QWidget::setEnabled);
    m_preview = new QTableWidget(this);
    m_preview->setObjectName(QStringLiteral("previewTable"));
    m_preview->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_drawing = new PointsPreview(this);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("summary"));
    m_skipped = new QPlainTextEdit(this);
    m_skipped->setObjectName(QStringLiteral("skippedLines"));
    m_skipped->setReadOnly(true);
    m_skipped->setMaximumHeight(90);

    auto* form = new QFormLayout;
    form->addRow(tr("Columns parted by"), m_delimiter);
    form->addRow(QString(), m_decimalComma);
    form->addRow(QString(), m_header);
    form->addRow(tr("x"), m_x);
    form->addRow(tr("y"), m_y);
    form->addRow(tr("z"), m_z);
    form->addRow(tr("Curve name"), m_curve);
    form->addRow(tr("Numbers in"), m_units);
    form->addRow(tr("Kind"), m_kind);
    form->addRow(QString(), m_closed);
    auto* fitRow = new QHBoxLayout;
    fitRow->addWidget(m_fit);
    fitRow->addWidget(m_fitTolerance, 1);
    form->addRow(QString(), fitRow);
    auto* top = new QHBoxLayout;
    top->addLayout(form);
    top->addWidget(m_drawing, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_preview, 1);
    layout->addWidget(m_summary);
    layout->addWidget(m_skipped);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    resize(820, 640);

    // the detected layout and columns first
    const io::TextLayout detected = io::detectLayout(m_text);
    m_delimiter->setCurrentIndex(m_delimiter->findData(int(detected.delimiter)));
    m_decimalComma->setChecked(detected.decimalComma);
    m_header->setChecked(detected.header);
    reread();
    const io::TextColumns columns = io::detectColumns(m_table);
    m_filling = true;
    m_x->setCurrentIndex(columns.x);
    m_y->setCurrentIndex(columns.y);
    m_z->setCurrentIndex(columns.z + 1);
    m_curve->setCurrentIndex(columns.curve + 1);
    m_filling = false;
    reread();
    for (QComboBox* c : {m_delimiter, m_x, m_y, m_z, m_curve})
        connect(c, &QComboBox::currentIndexChanged, this, &ImportPointsDialog::reread);
    for (QCheckBox* c : {m_decimalComma, m_header})
        connect(c, &QCheckBox::toggled, this, &ImportPointsDialog::reread);
}

void ImportPointsDialog::reread()
{
    if (m_filling)
        return;
    io::TextLayout layout;
    layout.delimiter = io::TextLayout::Delimiter(m_delimiter->currentData().toInt());
    layout.decimalComma = m_decimalComma->isChecked();
    layout.header = m_header->isChecked();
    m_table = io::splitTable(m_text, layout);
    // the column choices follow the table's columns, keeping what was chosen where it still exists
    m_filling = true;
    const int x = m_x->currentIndex(), y = m_y->currentIndex(), z = m_z->currentIndex(), curve = m_curve->currentIndex();
    QStringList names;
    for (int c = 0; c < m_table.columnCount; ++c)
        names << (c < m_table.header.size() ? tr("%1: %2").arg(c + 1).arg(m_table.header[c]) : tr("column %1").arg(c + 1));
    for (QComboBox* box : {m_x, m_y, m_z, m_curve}) {
        box->clear();
        if (box == m_z || box == m_curve)
            box->addItem(box == m_z ? tr("none (a plane curve)") : tr("none (blank lines part curves)"));
        box->addItems(names);
    }
    m_x->setCurrentIndex(std::clamp(x, 0, std::max(0, m_x->count() - 1)));
    m_y->setCurrentIndex(std::clamp(y < 0 ? 1 : y, 0, std::max(0, m_y->count() - 1)));
    m_z->setCurrentIndex(std::clamp(z, 0, m_z->count() - 1));
    m_curve->setCurrentIndex(std::clamp(curve, 0, m_curve->count() - 1));
    m_filling = false;
    const io::TextColumns columns{m_x->currentIndex(), m_y->currentIndex(), m_z->currentIndex() - 1, m_curve->currentIndex() - 1};
    m_points = io::pointsFromTable(m_table, columns, layout);

    // the first lines as the choices read them
    const int rows = std::min<int>(previewRows, int(m_table.rows.size()));
    m_preview->clear();
    m_preview->setColumnCount(m_table.columnCount);
    m_preview->setRowCount(rows);
    m_preview->setHorizontalHeaderLabels(names);
    QStringList lines;
    for (int r = 0; r < rows; ++r) {
        const auto& row = m_table.rows[std::size_t(r)];
        lines << QString::number(row.line);
        for (int c = 0; c < row.fields.size(); ++c)
            m_preview->setItem(r, c, new QTableWidgetItem(row.fields[c]));
    }
    m_preview->setVerticalHeaderLabels(lines);
    m_drawing->setPoints(&m_points);
    m_summary->setText(tr("%1 points in %2 curves; %3 lines give no point").arg(m_points.pointCount).arg(m_points.curves.size()).arg(m_points.skipped.size()));
    QStringList skipped;
    for (const auto& s : m_points.skipped)
        skipped << tr("line %1: %2").arg(s.line).arg(s.why);
    m_skipped->setPlainText(skipped.join(QLatin1Char('\n')));
    m_skipped->setVisible(!skipped.isEmpty());
}

std::vector<model::CurveData> ImportPointsDialog::curves() const
{
    const auto chosen = engine::CurveKind(m_kind->currentData().toInt());
    const bool fitting = m_fit->isChecked();
    const auto kind = fitting ? engine::CurveKind::CatmullRom : chosen;  // the points themselves, to be fitted
    std::vector<model::CurveData> out = io::curvesFromPoints(m_points, kind);
    const double scale = model::millimetresPerUnit(model::Units(m_units->currentData().toInt())) / model::millimetresPerUnit(m_drawingUnits);
    for (model::CurveData& c : out) {
        c.spec.closed = m_closed->isChecked() && !engine::isGraphKind(kind);
        if (scale != 1.0) {
            for (engine::Vec3& p : c.spec.points)
                p *= scale;
            for (engine::Vec3& m : c.spec.tangents)
                m *= scale;
        }
        if (fitting) {
            engine::FitOptions options;
            options.tolerance = m_fitTolerance->value();
            options.closed = m_closed->isChecked();
            engine::FitResult fit = chosen == engine::CurveKind::BSpline ? engine::fitBSpline(c.spec.points, options)
                                                                         : engine::fitBezier(c.spec.points, options);
            if (!fit.spec.points.empty())
                c.spec = std::move(fit.spec);
        }
    }
    return out;
}

}  // namespace curves::app
