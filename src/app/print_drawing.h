#pragma once
// Prints a project through the exporters' paint routine: at true scale by default (1 document mm
// is 1 mm of paper, centred) or fitted to the page, with a footer naming the file and the scale
// and, unless turned off, a calibration ruler drawn at true size whatever the drawing's scale
// (100 mm with millimetre ticks; 4 in with sixteenth-inch ticks for inch drawings), so that a
// printer that scales the page shows it. The curves stay vector paths, seen from the chosen view.

#include "engine/view_orientation.h"
#include "model/project.h"

class QPainter;
class QPrinter;

namespace curves::app {

struct PrintOptions {
    bool fitToPage = false;
    bool ruler = true;
    engine::StandardView view = engine::StandardView::Top;  // the side printed (the footer names it)
};

void printDrawing(QPrinter& printer, const model::Project& project, const QString& fileName, const PrintOptions& options);

// The ruler alone, its left end at (x, y) of the painter's device (the baseline; ticks go up),
// at `dotsPerMm`: in inches for inch drawings, else in millimetres. Returns its length in dots.
double paintCalibrationRuler(QPainter& painter, double x, double y, double dotsPerMm, model::Units units);

}  // namespace curves::app
