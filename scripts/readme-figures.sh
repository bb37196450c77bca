#!/usr/bin/env bash
# Regenerates the README's PNGs: runs the default job (which writes the
# figures of seed 1's plans to out/figures/) and the T-shape's atlas, and
# screenshots them in headless chromium. Needs Debian's chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release --quiet > /dev/null
mkdir -p out/atlas
cargo run --release --quiet -- map examples/tasks/t-shape.toml \
  --x -6:50:29 --z -6:32:20 --theta -20:20:3 --seeds 2 \
  -o out/atlas/t-shape.json --svg out/atlas/t-shape.svg > /dev/null
profile=$(mktemp -d)
shot() { # URL OUT WIDTH HEIGHT
  chromium --headless --no-sandbox --disable-gpu --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --hide-scrollbars --virtual-time-budget=3000 \
    --window-size="$3,$4" --screenshot="$2" "$1" 2>/dev/null
}
fig="$PWD/out/figures"
shot "file://$fig/t-shape.svg" docs/figures/t-shape-plan.png 780 560
shot "file://$fig/rectangular-prism-general.svg" docs/figures/rectangular-prism-plan.png 780 560
shot "file://$fig/t-shape-cones.svg" docs/figures/t-shape-cones.png 1400 430
shot "file://$fig/t-shape.html#frame=60&tree" docs/figures/t-shape-page.png 1000 720
shot "file://$PWD/out/atlas/t-shape.svg" docs/figures/t-shape-atlas.png 1320 522
rm -rf "$profile"
ls -l docs/figures
