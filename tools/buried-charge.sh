#!/bin/bash
# The buried-charge set of the report's section 6 (issue 18, docs/buried_charge.md): writes the
# decks (tools/buried_charge_decks.py), runs them one at a time with `ver run` and extracts the
# ejecta's shape with `ver ejecta`; the numbers at the Table 2 times go to OUT/ejecta_table.csv,
# Table 2 side by side to OUT/table2_compare.md, snapshots (tools/plot_run2d.py) to OUT/png/.
#
#   tools/buried-charge.sh [--quick] [--cell DZ] [--runs 1,2,3,4,6,7,8,9] [--tstop S]
#                          [--threads N] [--out DIR] [--ver PATH] [--reuse]
#                          [--stall-dt S] [--max-wall S] [--keep-going] [--decks DIR]
#
# --reuse: a run folder whose summary.json says completed is extracted, not run again.
# --stall-dt S: a run whose progress line shows dt < S s is interrupted (SIGINT: a restart dump)
# and counted as stalled, so is a run past --max-wall S seconds of wall time; --keep-going: a run that fails or stalls does not stop the set (the
# edits it wrote are extracted). Per run, OUT/runs.csv: status, time reached, cycles, wall and
# CPU seconds, cell updates per second, energy balance, mass change, steps cut, smallest step,
# threads, the session's autogroup nice, the load average at the start and the end, and the
# threads' seconds on a CPU and waiting for one (what a wall time above the CPU time waited for).
# --decks DIR: run the decks DIR/*.in as they are (variants written by hand or by another tool)
# instead of writing them with tools/buried_charge_decks.py. --no-png: no snapshots (they cost
# about as much CPU as a 1 cm run; tools/plot_ejecta.py draws the observation window).
# --quick: the CI check (one small deck, 1 cm cells, 30 us: seconds); the defaults: every run
# on dz = 0.5 cm (dr = 0.4 cm), to the last Table 2 time of its depth.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
reuse=0 quick=0 stall_dt=0 max_wall=0 keep_going=0 decks="" png=1 cell=0.5 runs=1,2,3,4,6,7,8,9 tstop="" threads=1 out="" ver="$here/build/release/ver"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --cell) cell=$2; shift ;;
    --runs) runs=$2; shift ;;
    --tstop) tstop=$2; shift ;;
    --threads) threads=$2; shift ;;
    --out) out=$2; shift ;;
    --ver) ver=$2; shift ;;
    --reuse) reuse=1 ;;
    --stall-dt) stall_dt=$2; shift ;;
    --max-wall) max_wall=$2; shift ;;
    --keep-going) keep_going=1 ;;
    --decks) decks=$2; shift ;;
    --no-png) png=0 ;;
    -h|--help) sed -n 2,22p "$0"; exit 0 ;;
    *) echo "buried-charge.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$ver" ] || { echo "buried-charge.sh: no ver executable at $ver (build it, or --ver PATH)" >&2; exit 2; }
py=/usr/bin/python3
if [ "$quick" = 1 ]; then
  out=${out:-$here/out/buried_charge_quick}
  gen=(--quick --cell 1 --tstop "${tstop:-3e-5}")
else
  out=${out:-$here/out/buried_charge}
  gen=(--cell "$cell" --runs "$runs")
  [ -n "$tstop" ] && gen+=(--tstop "$tstop")
fi
mkdir -p "$out/decks"
if [ -n "$decks" ]; then
  ls "$decks"/*.in > "$out/decks.txt"
else
  "$py" "$here/tools/buried_charge_decks.py" "${gen[@]}" --out "$out/decks" \
    --vpdata "$here/data/VP_data" > "$out/decks.txt"
fi
# one run: ver run with the stall watchdog (the progress lines' dt; ver run flushes each line);
# every second the run's threads' scheduler times (/proc/PID/task/*/schedstat: on a CPU, waiting
# for one) go to RUN_DIR.sched and the load average at the start and the end to RUN_DIR.load
run_one() {
  local deck=$1 run_dir=$2 log=$3 pid rc=0 dt start=$SECONDS n=0 load0
  rm -f "$run_dir.stalled" "$run_dir.sched"
  load0=$(cut -d' ' -f1 /proc/loadavg 2> /dev/null || true)
  "$ver" run "$deck" --out "$run_dir" --force --threads "$threads" > "$log" 2>&1 &
  pid=$!
  while kill -0 "$pid" 2> /dev/null; do
    sleep 1
    n=$((n + 1))
    cat /proc/"$pid"/task/*/schedstat 2> /dev/null |
      awk '{ c += $1; w += $2 } END { if (NR) printf "%.3f %.3f\n", c / 1e9, w / 1e9 }' \
        > "$run_dir.sched.new" && [ -s "$run_dir.sched.new" ] && mv "$run_dir.sched.new" "$run_dir.sched"
    [ "$stall_dt" != 0 ] || [ "$max_wall" != 0 ] || continue
    [ $((n % 5)) = 0 ] || continue
    dt=$(awk '$1 == "cycle" && $7 == "dt" { d = $9 } END { print d }' "$log")
    if [ "$stall_dt" != 0 ] && [ -n "$dt" ] &&
      awk -v d="$dt" -v s="$stall_dt" 'BEGIN { exit !(d + 0 < s + 0) }'; then
      echo "dt = $dt s < $stall_dt s" > "$run_dir.stalled"
    elif [ "$max_wall" != 0 ] && [ $((SECONDS - start)) -gt "$max_wall" ]; then
      echo "wall time over $max_wall s" > "$run_dir.stalled"
    else
      continue
    fi
    kill -INT "$pid" 2> /dev/null || true
    break
  done
  rm -f "$run_dir.sched.new"
  echo "$load0 $(cut -d' ' -f1 /proc/loadavg 2> /dev/null || true)" > "$run_dir.load"
  wait "$pid" || rc=$?
  return "$rc"
}
runs_csv="$out/runs.csv"
# the session's autogroup nice (`echo N > /proc/$$/autogroup`): with other sessions busy, a
# group at nice 10 gets a few per cent of a core (docs/buried_charge.md, "Wall against CPU")
autogroup_nice=$(awk '{ print $3 }' /proc/self/autogroup 2> /dev/null || true)
echo "run,status,t_us,cells,cycles,wall_s,cpu_s,cell_updates_per_wall_s,cell_updates_per_cpu_s,energy_error,mass_change,steps_cut,dt_min_s,threads,autogroup_nice,load_start,load_end,thread_cpu_s,runqueue_wait_s" > "$runs_csv"
failures=0
table="$out/ejecta_table.csv"
echo "run,t_us,height_cm,base_width_cm,width_third_cm,width_two_thirds_cm,mass_height_cm,mass_base_width_cm,mass_width_third_cm,mass_width_two_thirds_cm,wall_s,cycles" > "$table"
while read -r deck; do
  name=$(basename "$deck" .in)
  run_dir="$out/$name"
  if [ "$reuse" = 1 ] && grep -q '"status": "completed"' "$run_dir/summary.json" 2>/dev/null; then
    echo "$name: reusing $run_dir"
  else
    rc=0
    TIMEFORMAT='%R %U %S'
    { time run_one "$deck" "$run_dir" "$out/$name.log" 2> /dev/null; } 2> "$out/$name.time" || rc=$?
    if [ "$rc" != 0 ]; then
      echo "buried-charge.sh: ver run $deck failed or stalled (log: $out/$name.log)" >&2
      cat "$run_dir.stalled" 2> /dev/null >&2 || true
      tail -3 "$out/$name.log" >&2
      failures=$((failures + 1))
      [ "$keep_going" = 1 ] && [ -f "$run_dir/timing.json" ] || exit 1
    fi
  fi
  "$py" - "$run_dir" "$out/$name.time" "$name" "$autogroup_nice" >> "$runs_csv" <<'PY'
import json, os, sys
d, timef, name, nice = sys.argv[1:5]
s = json.load(open(os.path.join(d, "summary.json")))
w = json.load(open(os.path.join(d, "timing.json")))
status = s["status"].split(":")[0]
if os.path.exists(d + ".stalled"):
    why = open(d + ".stalled").read().strip()
    status = ("interrupted (" if why.startswith("wall") else "stalled (") + why + ")"
cpu = ""
if os.path.exists(timef):
    f = open(timef).read().split()
    cpu = f"{float(f[1]) + float(f[2]):.1f}" if len(f) >= 3 else ""
upd = w["cells"] * w["cycles"]


def extra(path, n):
    """n numbers of RUN_DIR.load (load average at the start, the end) or RUN_DIR.sched (the
    threads' seconds on a CPU and waiting for one, last sampled), blanks when absent"""
    f = open(path).read().split() if os.path.exists(path) else []
    return ",".join(f[:n] if len(f) >= n else [""] * n)


rate_cpu = f"{upd / float(cpu):.3g}" if cpu else ""
print(f"{name},{status},{1e6 * s['t']:.2f},{w['cells']},{w['cycles']},{w['wall_seconds']:.1f},{cpu},"
      f"{w['cell_updates_per_second']:.3g},{rate_cpu},{s['energy']['relative_error']:.2g},"
      f"{s['mass']['relative_change']:.2g},{s['retries']},{s['dt_min']:.2g},{w['threads']},{nice},"
      f"{extra(d + '.load', 2)},{extra(d + '.sched', 2)}")
PY
  wall=$("$py" -c "import json,sys; print('%.1f' % json.load(open(sys.argv[1]))['wall_seconds'])" "$run_dir/timing.json")
  "$ver" ejecta "$run_dir" > "$out/$name.ejecta.log"
  cycles=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1])).get('cycles', ''))" "$run_dir/summary.json")
  # every output time but t = 0: the columns of Table 2 (outer contour, then mass-bearing one)
  awk -F, -v run="$name" -v wall="$wall" -v cycles="$cycles" \
    'NR > 2 && $1 > 0 { print run "," $1 "," $2 "," $3 "," $4 "," $5 "," $9 "," $10 "," $11 "," $12 "," wall "," cycles }' \
    "$run_dir/ejecta.csv" >> "$table"
  # the report's Fig 11-13 style snapshots (materials and density at every output time)
  if [ "$quick" = 0 ] && [ "$png" = 1 ]; then
    "$py" "$here/tools/plot_run2d.py" "$run_dir" --stem run --out-dir "$out/png/$name" \
      > /dev/null 2>&1 || echo "buried-charge.sh: no snapshots for $name (tools/plot_run2d.py)" >&2
  fi
  echo "$name: $(printf '%.1f' "$wall") s, $cycles cycles"
done < "$out/decks.txt"
# Table 2 side by side: each shot against the run of its depth at the nearest output time
"$py" - "$table" "$here/tools/buried_charge_decks.py" > "$out/table2_compare.md" <<'PY'
import csv, importlib.util, sys
spec = importlib.util.spec_from_file_location("decks", sys.argv[2])
decks = importlib.util.module_from_spec(spec)
spec.loader.exec_module(decks)
table2 = {"12-1": (19.9, 13.0, 9.4, 2.9), "12-2": (22.9, 14.5, 9.8, 4.3),
          "13-1": (27.9, 16.1, 11.1, 5.2), "13-2": (29.1, 16.7, 11.9, 6.2),
          "14-1": (32.8, 17.7, 11.8, 6.9), "14-2": (31.1, 17.6, 12.4, 8.2),
          "16-1": (17.3, 11.5, 7.8, 6.5), "15-1": (17.7, 12.3, 9.8, 8.4),
          "17-1": (19.9, 13.1, 10.1, 8.8), "16-2": (22.0, 17.3, 13.8, 16.4),
          "17-2": (24.6, 17.3, 14.3, 16.5), "15-2": (24.2, 20.7, 18.5, 19.2)}
rows = list(csv.DictReader(open(sys.argv[1])))
print("| run | shot | t us (run) | base cm (Table 2, ours, diff) | 1/3 width | 2/3 width | "
      "height | mass-bearing: base, 1/3, 2/3, height |")
print("|---|---|---|---|---|---|---|---|")
def rel(ours, theirs):
    try:
        return f"{theirs}, {float(ours):.1f}, {100 * (float(ours) - theirs) / theirs:+.0f} %"
    except ValueError:
        return f"{theirs}, -, -"
for row in rows:
    name = row["run"]
    num = int(name.split("run")[1].split("_")[0]) if "run" in name else None
    if num not in decks.RUNS:
        continue
    dob = decks.RUNS[num][0]
    t = float(row["t_us"])
    for shot, ts in decks.TABLE2[dob]:
        if abs(ts - t) > 0.05:
            continue
        b, w1, w2, hgt = table2[shot]
        print(f"| {name} | {shot} | {t:.1f} | {rel(row['base_width_cm'], b)} | "
              f"{rel(row['width_third_cm'], w1)} | {rel(row['width_two_thirds_cm'], w2)} | "
              f"{rel(row['height_cm'], hgt)} | {row['mass_base_width_cm']}, "
              f"{row['mass_width_third_cm']}, {row['mass_width_two_thirds_cm']}, "
              f"{row['mass_height_cm']} |")
PY
echo "buried-charge.sh: $(($(wc -l < "$table") - 1)) rows in $table; Table 2 side by side in $out/table2_compare.md; per run: $runs_csv"
[ "$failures" = 0 ] || { echo "buried-charge.sh: $failures run(s) failed or stalled (--keep-going)" >&2; exit 1; }
[ "$(wc -l < "$table")" -gt 1 ] || { echo "buried-charge.sh: no output times extracted" >&2; exit 1; }
