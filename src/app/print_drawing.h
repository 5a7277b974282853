#pragma once
// Prints a project through the exporters' paint routine: at true scale by default (1 document mm
// is 1 mm of paper, centred; a ruler confirms it) or fitted to the page, with a footer naming the
// file and the scale. The curves stay vector paths.

#include "model/project.h"

class QPrinter;

namespace curves::app {

void printDrawing(QPrinter& printer, const model::Project& project, const QString& fileName, bool fitToPage);

}  // namespace curves::app
