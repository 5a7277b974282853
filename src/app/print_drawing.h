#pragma once
// Paints a project onto a printer page at true scale (1 document mm is 1 mm of paper), centred,
// with a footer naming the file and the scale. The curves stay vector paths.

#include "model/project.h"

class QPrinter;

namespace curves::app {

void printDrawing(QPrinter& printer, const model::Project& project, const QString& fileName);

}  // namespace curves::app
