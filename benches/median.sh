#!/bin/sh
# Run a bench's summary N times and print, per row, the median of each time column (the
# figures between the first and the last '|', as "1.23 ms") and of each ratio column (the
# figures after the last '|'), for a shared machine whose speed changes from minute to minute.
#
#   benches/median.sh paths 5      (or glyphs; the flatten summary ends with errors, not ratios)
#
# Extra arguments go to cargo (e.g. --features ...). RAW=FILE keeps every run's rows there.
set -e
bench=${1:?bench name: paths, glyphs, shaping, drawing, svg or flatten}
runs=${2:-5}
shift 2 || shift $#
here=$(dirname "$0")
out=${RAW:-$(mktemp)}
[ -n "$RAW" ] || trap 'rm -f "$out"' EXIT
: >"$out"
i=0
while [ "$i" -lt "$runs" ]; do
    cargo bench --quiet --manifest-path "$here/Cargo.toml" --bench "$bench" "$@" -- \
        --summary-only 2>/dev/null | grep '|' >>"$out"
    i=$((i + 1))
done
awk -F'|' -v runs="$runs" '
    function med(key, j,    m, a, b, x) {
        m = count[key, j];
        for (a = 1; a <= m; a++) s[a] = v[key, j, a];
        # Insertion sort of the column (numbers, or a header word).
        for (a = 2; a <= m; a++) { x = s[a]; b = a - 1;
            while (b >= 1 && s[b] + 0 > x + 0) { s[b + 1] = s[b]; b-- } s[b + 1] = x }
        return s[int((m + 1) / 2)];
    }
    function show(ns) {
        if (ns >= 1e6) return sprintf("%.2f ms", ns / 1e6);
        if (ns >= 1e3) return sprintf("%.2f µs", ns / 1e3);
        return sprintf("%.0f ns", ns);
    }
    # Rows are keyed by their table (the header above them: no digits after its last bar) and
    # their text before the first bar. A header is printed as it came.
    {
        header = $NF !~ /[0-9]/;
        if (header) table = $0;
        key = table "\t" $1;
        if (!(key in seen)) { seen[key] = 1; order[++rows] = key; text[key] = $0 }
        if (header) next;
        # Times: number-unit pairs between the first and the last bar, in nanoseconds.
        n = split($2, t, " "); k = 0;
        for (j = 1; j + 1 <= n; j += 2) {
            f = t[j + 1] == "s" ? 1e9 : t[j + 1] == "ms" ? 1e6 : t[j + 1] == "ns" ? 1 : 1e3;
            w[key, ++k, ++tc[key, k]] = t[j] * f;
        }
        times[key] = k;
        n = split($NF, r, " "); cols[key] = n;
        for (j = 1; j <= n; j++) v[key, j, ++count[key, j]] = r[j]
    }
    END {
        for (q = 1; q <= rows; q++) {
            key = order[q];
            if (!(key in cols)) { print text[key]; continue }
            split(key, parts, "\t"); line = parts[2] "|";
            for (j = 1; j <= times[key]; j++) {
                m = tc[key, j];
                for (a = 1; a <= m; a++) s[a] = w[key, j, a];
                for (a = 2; a <= m; a++) { x = s[a]; b = a - 1;
                    while (b >= 1 && s[b] > x) { s[b + 1] = s[b]; b-- } s[b + 1] = x }
                line = line sprintf(" %10s", show(s[int((m + 1) / 2)]));
            }
            line = line " |";
            for (j = 1; j <= cols[key]; j++) line = line sprintf(" %8s", med(key, j));
            print line;
        }
        printf "(median of %d runs per figure)\n", runs;
    }' "$out"
