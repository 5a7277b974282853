#!/usr/bin/env bash
# Takes the window screenshots shown in README.md, in a fresh settings directory (the first
# layout), with the screenshot tool of the developers' shared folder. Run after a release build:
#   bash docs/screenshots/take.sh [build/release/bin/curvedesigner] [../shared/tools/screenshot.sh]
set -euo pipefail
cd "$(dirname "$0")/../.."
exe=$(realpath "${1:-build/release/bin/curvedesigner}")
shot=${2:-../shared/tools/screenshot.sh}
take() {  # name example [settings...]
    local name=$1 example=$2; shift 2
    local home; home=$(mktemp -d)
    mkdir -p "$home/.config/Curve Designer"
    printf '%s\n' "$@" > "$home/.config/Curve Designer/curvedesigner.conf"
    HOME=$home bash "$shot" "docs/screenshots/$name.png" --wait 4 -- "$exe" "resources/examples/$example.curves"
    rm -rf "$home"
}
take main-window chapter-function-spline
take curvature-comb cardinal-tension '[view]' 'comb=true' 'polygon=true'
