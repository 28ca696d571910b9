# Sourced by the whole-process bench scripts (text.sh, svg_cli.sh): `measure NAME COMMAND...`
# runs COMMAND $RUNS times (default 5) and prints the median wall time and the last run's peak
# resident memory. Needs $tmp, a scratch folder.
measure() {
  local name=$1; shift
  local runs=${RUNS:-5} times=() mem=0
  for _ in $(seq "$runs"); do
    /usr/bin/time -o "$tmp/time" -f "%e %M" "$@" >/dev/null 2>&1
    local out; out=$(tail -1 "$tmp/time")
    times+=("${out% *}"); mem=${out#* }
  done
  local med; med=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (runs + 1) / 2 ))p")
  printf '%-34s %8s s %8s KiB\n' "$name" "$med" "$mem"
}
