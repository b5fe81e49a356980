#!/bin/sh
# The sweep that chose the methods' BARN parameters in samples/benchmarks/barn.json (README,
# "BARN in one command"): one parameter at a time around the protocol's values, every method,
# every world of ROOMS, BARN's rules and score. Prints a Markdown table of mean score (and
# success rate) per method and value; the best value of each parameter per method is the one
# kept, unless a neighbour's score is within noise and safer (fewer collisions).
#
#   tools/barn_sweep.sh build/app/apfm/apfm ROOMS_DIR [JOBS] [KEYS...]
#
# ROOMS_DIR holds world_N.world and optimal_paths.csv (BARN's, or `apfm bench make-barn`'s).
# KEYS limit the sweep to some of: speed step_time threshold gamma k_rep range_max (a key=v1,v2
# sweeps those values instead). BENCHMARK=FILE sweeps around another protocol file (a second
# pass around the first pass's choice) instead of the built-in barn.
set -eu

apfm=${1:?usage: barn_sweep.sh APFM ROOMS_DIR [JOBS] [KEYS...]}
rooms=${2:?usage: barn_sweep.sh APFM ROOMS_DIR [JOBS] [KEYS...]}
jobs=${3:-2}
shift 2
[ $# -gt 0 ] && shift
keys=${*:-speed step_time threshold gamma k_rep}
methods=laplace,gaussian,sech,logistic,apf

values() {
  case $1 in
    *=*) echo "${1#*=}" | tr , ' ' ;;
    speed) echo 1.0 1.5 2.0 ;;
    step_time) echo 0.05 0.1 0.2 ;;
    threshold) echo 0.5 1.0 1.5 2.0 ;;
    gamma) echo 3 6.36 12 ;;
    k_rep) echo 0.001 0.003 0.01 ;;
    range_max) echo 3 6 30 ;;
    *) echo "barn_sweep.sh: unknown key '$1'" >&2; exit 2 ;;
  esac
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

row() {  # $1: label, $2: params file or ""
  params=${2:+--params $2}
  # shellcheck disable=SC2086
  "$apfm" evaluate --benchmark "${BENCHMARK:-barn}" --rooms "$rooms" --kernels $methods --jobs "$jobs" \
    $params --out "$work/r.csv" --summary "$work/s.json" >/dev/null 2>"$work/err" ||
    { cat "$work/err" >&2; exit 1; }
  jq -r --arg row "$1" '"| " + $row + " | " +
    ([.methods[] | ((.mean_score // 0) * 1000 | round / 1000 | tostring) + " (" +
      ((.success.rate * 100) | round | tostring) + " %)"] | join(" | ")) + " |"' "$work/s.json"
}

echo "| parameters | $(echo $methods | sed 's/,/ | /g') |"
echo "|---|---|---|---|---|---|"
row "protocol (${BENCHMARK:-barn.json})" ""
for key in $keys; do
  for v in $(values "$key"); do
    printf '{"%s": %s}\n' "${key%%=*}" "$v" >"$work/p.json"
    row "${key%%=*} $v" "$work/p.json"
  done
done
