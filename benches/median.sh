#!/bin/sh
# Run a bench's summary N times and print, per row, the median of each ratio column (the
# figures after the last '|'), for a shared machine whose speed changes from minute to minute.
#
#   benches/median.sh paths 5      (or glyphs; the flatten summary ends with errors, not ratios)
set -e
bench=${1:?bench name: paths, glyphs or flatten}
runs=${2:-5}
here=$(dirname "$0")
out=$(mktemp)
trap 'rm -f "$out"' EXIT
i=0
while [ "$i" -lt "$runs" ]; do
    cargo bench --quiet --manifest-path "$here/Cargo.toml" --bench "$bench" -- --summary-only \
        2>/dev/null | grep '|' >>"$out"
    i=$((i + 1))
done
awk -F'|' -v runs="$runs" '
    # Rows are keyed by their table (the header above them: no digits after its last bar) and
    # their text before the first bar.
    {
        if ($NF !~ /[0-9]/) table = $NF;
        key = table "\t" $1; n = split($NF, r, " ");
        if (!(key in seen)) { seen[key] = 1; order[++rows] = key; cols[key] = n }
        for (j = 1; j <= n; j++) v[key, j, ++count[key, j]] = r[j]
    }
    END {
        for (k = 1; k <= rows; k++) {
            key = order[k]; split(key, parts, "\t"); line = parts[2] "|";
            for (j = 1; j <= cols[key]; j++) {
                m = count[key, j];
                for (a = 1; a <= m; a++) s[a] = v[key, j, a];
                # Insertion sort of the column (numbers, or a header word).
                for (a = 2; a <= m; a++) { x = s[a]; b = a - 1;
                    while (b >= 1 && s[b] + 0 > x + 0) { s[b + 1] = s[b]; b-- } s[b + 1] = x }
                line = line " " s[int((m + 1) / 2)];
            }
            print line;
        }
        printf "(median of %d runs per ratio)\n", runs;
    }' "$out"
