#!/bin/sh
# Makes the Inkscape-written test files from source-a4.svg and source-scaled.svg with Debian's
# inkscape (1.2.2 made the committed ones): run it here, with `apt-get install inkscape`.
set -e
cd "$(dirname "$0")"
export HOME="$(mktemp -d)"  # no preferences of the user's
ink() { inkscape "$1" --actions="$2" 2>/dev/null; }
# Inkscape's own SVG, shapes kept as shapes (rect, circle, ...), layers and sodipodi attributes kept.
ink source-a4.svg "export-filename:a4-inkscape.svg;export-do"
# Plain SVG with every shape turned into a path by Inkscape (its path data: relative commands, implicit repeats).
ink source-a4.svg "select-by-id:line100,box,ring,oval,triangle,zigzag,curvy,turned-line,locked-line;object-to-path;export-filename:a4-paths.svg;export-plain-svg;export-do"
# A page of 100 mm × 50 mm whose user unit is a quarter millimetre.
ink source-scaled.svg "export-filename:scaled-inkscape.svg;export-do"
