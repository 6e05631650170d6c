#!/usr/bin/env bash
# The 2D host on 1 and 2 threads (issue 17's goal: a run of about 1e5 cells at least 1.7 times
# faster on 2 threads, bit for bit): the deck of two ideal gases in r-z of `ver run`'s test
# (data/decks2d/two_gases2d.in) on NR x NZ cells (default 316 x 316 = 99856), in Lagrangian and
# in Eulerian mode (--mode both, the default) or one of them; runs `ver run` on it with
# --threads 1 and --threads 2 (each REPEAT times, the fastest kept), prints the wall times, the
# ratio and the parts of timing.json, and checks that the two runs' last VTK files are byte for
# byte the same (exit code 1 otherwise). Run it on a quiet machine: the figures of a loaded one
# are not a speed-up.
#
#   tools/bench2d_threads.sh [--mode lagrangian|eulerian|both] [--cells NR,NZ] [--tstop S]
#                            [--repeat N] [--ver build/release/ver] [--out DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
mode=both cells=316,316 tstop=1.0e-7 repeat=1 ver="$here/build/release/ver"
out="$here/out/bench2d_threads"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --mode) mode=$2; shift 2 ;;
    --cells) cells=$2; shift 2 ;;
    --tstop) tstop=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --ver) ver=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "bench2d_threads.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x "$ver" ]] || { echo "bench2d_threads.sh: $ver is not an executable (build first)" >&2; exit 2; }
case "$mode" in
  both) modes="lagrangian eulerian" ;;
  lagrangian | eulerian) modes=$mode ;;
  *) echo "bench2d_threads.sh: --mode is lagrangian, eulerian or both, not $mode" >&2; exit 2 ;;
esac
py=/usr/bin/python3
status=0
for m in $modes; do
  dir="$out/$m"
  mkdir -p "$dir"
  deck="$dir/gases2d.in"
  # the test deck of `ver run` (data/decks2d/two_gases2d.in) without its tracers and dumps, in
  # the mode asked, to tstop
  sed -e "s/tstop = [^ ]*/tstop = $tstop/" -e "s/edit = [^ ]*//" -e "s/progress = 1/progress = 1000000000/" \
    -e "s/^control$/control\n  mode = $m/" -e '/^tracer$/,/^endtracer$/d' -e '/^edit$/,/^endedit$/d' \
    "$here/data/decks2d/two_gases2d.in" > "$deck"
  best() {  # best wall time of REPEAT runs on $1 threads into $dir/t$1
    local threads=$1 b=""
    for ((k = 0; k < repeat; ++k)); do
      "$ver" run "$deck" --out "$dir/t$threads" --force --quiet --cells "$cells" --threads "$threads"
      local w
      w=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_seconds'])" \
        "$dir/t$threads/timing.json")
      if [[ -z "$b" ]] || "$py" -c "import sys; sys.exit(0 if $w < $b else 1)"; then b=$w; fi
    done
    echo "$b"
  }
  echo "== $m"
  echo "load before: $(uptime)"
  t1=$(best 1)
  t2=$(best 2)
  echo "load after:  $(uptime)"
  "$py" - "$dir" "$t1" "$t2" <<'PY' || status=1
import json, os, sys
out, t1, t2 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
cycle = {}
for threads in (1, 2):
    t = json.load(open(os.path.join(out, f"t{threads}", "timing.json")))
    parts = ", ".join(f"{k} {v['wall_seconds']:.2f} s" for k, v in t["parts"].items())
    cycle[threads] = sum(v["wall_seconds"] for v in t["parts"].values())
    best = t1 if threads == 1 else t2
    print(f"{threads} thread(s): {t['cells']} cells, {t['cycles']} cycles, best wall {best:.2f} s; "
          f"the last run: {t['wall_seconds']:.2f} s wall, {cycle[threads]:.2f} s in the cycle ({parts})")
print(f"ratio 1 / 2 threads: {t1 / t2:.2f} of the best runs' wall time (set-up and output included), "
      f"{cycle[1] / cycle[2]:.2f} of the last runs' cycle (goal: at least 1.7)")
s1 = json.load(open(os.path.join(out, "t1", "summary.json")))
last = s1["vtk"][-1]["file"]
same = open(os.path.join(out, "t1", last), "rb").read() == open(os.path.join(out, "t2", last), "rb").read()
print(f"{last} of 1 and 2 threads: {'the same bytes' if same else 'DIFFERENT'}")
sys.exit(0 if same else 1)
PY
done
exit $status
