#!/usr/bin/env bash
# Text to PNG as whole processes: casteljau against hb-view (Debian's libharfbuzz-bin) on the
# same 1,000-word paragraph at 16 px, DejaVu Sans, black on white as hb-view draws it. hb-view
# does not wrap, so both get the paragraph broken into lines of 12 words; casteljau also runs
# wrapping it itself at 800 px.
# Reports the median wall time of 5 runs and the peak resident memory.
# Usage: benches/text.sh   (needs hb-view: apt-get install libharfbuzz-bin)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
bin=target/release/casteljau
font=fonts/DejaVuSans.ttf
tmp=$(mktemp -d)
python3 - "$tmp" <<'PY'
import random, sys
words = ("the quick brown fox jumps over lazy dog curves bezier casteljau raster exact area "
         "glyph outline font shaping kerning ligature spline tangent hull subdivision of a "
         "and to in is with for on by pixel coverage").split()
rng = random.Random(1)
seq = [rng.choice(words) for _ in range(1000)]
open(sys.argv[1] + "/para.txt", "w").write(" ".join(seq) + "\n")
open(sys.argv[1] + "/lines.txt", "w").write("\n".join(" ".join(seq[i:i + 12]) for i in range(0, 1000, 12)) + "\n")
PY
source benches/measure.sh
echo "1,000 words at 16 px, DejaVu Sans: median wall time of 5 runs, peak RSS"
measure "casteljau, lines given" $bin text "$(cat "$tmp/lines.txt")" -f $font --font-size 16 --background white -o "$tmp/c1.png"
measure "casteljau, wrapped at 800 px" $bin text "$(cat "$tmp/para.txt")" -f $font --font-size 16 --width 800 --background white -o "$tmp/c2.png"
measure "hb-view, lines given" hb-view --font-size=16 --text-file="$tmp/lines.txt" -o "$tmp/h.png" $font
rm -rf "$tmp"
