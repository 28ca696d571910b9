#!/usr/bin/env bash
# SVG to PNG as whole processes: `casteljau svg` against resvg's CLI (0.51, installed here with
# `cargo install` into target/resvg-cli the first time; not in CI), on the Ghostscript tiger at
# 300, 1024, 2048 and 8192 px wide, and on the resvg suite's 683 files one process each.
# Reports the median wall time of 3 runs and the peak resident memory.
# Usage: benches/svg_cli.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
ours=target/release/casteljau
resvg=target/resvg-cli/bin/resvg
[ -x "$resvg" ] || cargo install -q resvg --version 0.51.0 --root target/resvg-cli
tiger=benches/data/Ghostscript_Tiger.svg
suite=tests/fixtures/svg-suite
tmp=$(mktemp -d)
RUNS=3
source benches/measure.sh
echo "SVG to PNG: median wall time of 3 runs, peak RSS"
for w in 300 1024 2048 8192; do
  measure "casteljau svg, tiger at $w px" $ours svg $tiger -o "$tmp/c.png" --width $w --skip-system-fonts
  measure "resvg, tiger at $w px" $resvg $tiger "$tmp/r.png" -w $w --skip-system-fonts
done
each() { # command prefix: one process per suite file
  find $suite/tests -name '*.svg' | while read -r f; do "$@" "$f" || true; done
}
ours_one() { $ours svg "$1" -o "$tmp/c.png" --width 300 --font-dir $suite/fonts --skip-system-fonts --allow-external-files 2>/dev/null; }
resvg_one() { $resvg "$1" "$tmp/r.png" -w 300 --use-fonts-dir $suite/fonts --skip-system-fonts 2>/dev/null; }
export -f ours_one resvg_one
export ours resvg suite tmp
measure "casteljau svg, suite, file by file" bash -c "$(declare -f each); each ours_one"
measure "resvg, suite, file by file" bash -c "$(declare -f each); each resvg_one"
measure "casteljau svg DIR, suite" $ours svg $suite/tests -o "$tmp/suite" --width 300 --font-dir $suite/fonts --skip-system-fonts --allow-external-files
rm -rf "$tmp"
