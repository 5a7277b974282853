#!/usr/bin/env bash
# Renders the picture of each curve kind shown in README.md from the bundled examples, with the
# program's own PNG export (control points included). Run after a release build:
#   bash docs/kinds/render.sh [build/release/bin/curvedesigner]
set -euo pipefail
cd "$(dirname "$0")/../.."
exe=${1:-build/release/bin/curvedesigner}
render() {  # kind example
    "$exe" --export "docs/kinds/$1.png" --control-points --width 300 "resources/examples/$2.curves"
    convert "docs/kinds/$1.png" -bordercolor white -border 10 "docs/kinds/$1.png"  # ImageMagick: some air
}
render polynomial chapter-cubic
render function chapter-function-spline
render natural closed-natural
render hermite chapter-hermite
render catmull-rom chapter-catmull-rom
render cardinal cardinal-tension
render bezier bezier-outline
render bspline bspline-outline
render hobby looks-right
