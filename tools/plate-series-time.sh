#!/usr/bin/env bash
# The CPU time of the six-deck Eulerian plate series (data/decks/plate_<U>kms.in, 0.005 cm cells,
# one thread) for one or more `ver` binaries, run back to back deck by deck (binary A then B on
# the same deck before the next deck), so that a shared machine's load hits both alike. Prints
# per deck and binary the user CPU seconds and the cycles, and the load (uptime) at the start
# and the end. The run folders go to OUTPUT_DIR/<binary index>/plate_<U>kms (compare them with
# tools/compare_runs.py).
# usage: bash tools/plate-series-time.sh OUTPUT_DIR BINARY [BINARY ...]
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  echo "usage: $0 OUTPUT_DIR BINARY [BINARY ...]" >&2
  exit 2
fi
out="$1"
shift
echo "start: $(uptime)"
declare -A total
for u in 0p5 1 3 5 7 9; do
  b=0
  for bin in "$@"; do
    dir="${out}/${b}/plate_${u}kms"
    mkdir -p "$(dirname "${dir}")"
    cpu=$( { /usr/bin/time -f '%U' "${bin}" run "data/decks/plate_${u}kms.in" --out "${dir}" \
      --force --quiet --no-bar >/dev/null; } 2>&1 | tail -n 1)
    cycles=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['cycles'])" \
      "${dir}/summary.json")
    printf 'plate_%skms  binary %d  %8.2f s user  %6d cycles\n' "${u}" "${b}" "${cpu}" "${cycles}"
    total[${b}]=$(/usr/bin/python3 -c "print(${total[${b}]:-0} + ${cpu})")
    b=$((b + 1))
  done
done
for ((b = 0; b < $#; ++b)); do
  printf 'series  binary %d  %8.2f s user\n' "${b}" "${total[${b}]}"
done
echo "end: $(uptime)"
