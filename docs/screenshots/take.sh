#!/usr/bin/env bash
# Takes the window screenshots shown in README.md, in a fresh settings directory (the first
# layout), with the screenshot tool of the developers' shared folder. Run after a release build:
#   bash docs/screenshots/take.sh [build/release/bin/curvedesigner] [../shared/tools/screenshot.sh]
set -euo pipefail
cd "$(dirname "$0")/../.."
exe=$(realpath "${1:-build/release/bin/curvedesigner}")
shot=${2:-../shared/tools/screenshot.sh}
take() {  # name example [settings...]; XDOTOOL_KEYS: keys pressed once the window is up
    local name=$1 example=$2; shift 2
    local home; home=$(mktemp -d)
    mkdir -p "$home/.config/Curve Designer"
    printf '%s\n' "$@" > "$home/.config/Curve Designer/curvedesigner.conf"
    HOME=$home bash "$shot" "docs/screenshots/$name.png" --wait 4 -- "$exe" "resources/examples/$example.curves"
    rm -rf "$home"
}
take main-window chapter-function-spline
take curvature-comb cardinal-tension '[view]' 'comb=true' 'polygon=true'
take four-views trefoil-knot                          # a space example opens in Four Views
# View > 3-D alone, in perspective: real key presses and clicks (the session tool of the shared
# folder), then the window's 1400 x 900 of the screen
session() {  # name example steps...
    local name=$1 example=$2; shift 2
    local home out; home=$(mktemp -d); out=$(mktemp -d)
    printf '%s\n' "$@" "shot $name" > "$out/steps"
    HOME=$home bash "$(dirname "$shot")/user-session.sh" "$out/steps" --out "$out" -- "$exe" "resources/examples/$example.curves" >/dev/null
    convert "$out/$name.png" -crop 1400x900+0+0 +repage "docs/screenshots/$name.png" && echo "saved docs/screenshots/$name.png"
    rm -rf "$home" "$out"
}
session space-view pipe-route 'wait 2' 'key ctrl+4' 'wait 1' 'drag 800 250 770 235' 'click 902 667' 'wait 1'
# Judging a curve: Compare Kinds (K), the Curvature panel (Ctrl+Shift+G), a measurement (M) from
# the second point to the third
session judging chapter-catmull-rom 'wait 2' 'key k' 'key ctrl+shift+g' 'wait 1' 'key m' 'click 454 342' 'wait 1' 'click 763 136' 'wait 1'
# Bézier node types (a diamond at each corner, a square at the smooth node, a square with a dot
# at the symmetric one) and the Transform tool (T) turning the heart by its knob
session transform-tool bezier-nodes 'wait 2' 'key t' 'wait 1' 'press 635 132 725 165' 'wait 1'
# File ▸ Import ▸ SVG… (Ctrl+I) of the Inkscape-written test page into a new drawing: the report
# (its text is left out) answered with Import, the shapes at true size in millimetres
session import-svg bezier-outline 'wait 2' 'key ctrl+n' 'wait 1' 'key ctrl+i' 'wait 2' 'window Import SVG' \
    "type $PWD/tests/data/svg/inkscape/a4-inkscape.svg" 'key Return' 'wait 2' 'window Import a4' 'key Return' 'wait 2' 'window main' 'wait 1'
