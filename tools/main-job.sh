#!/usr/bin/env bash
# The main job on the shipped data:
#  1. the PTE Hugoniot of the report's sand (VP_data row SAND) and the Hugoniot of its solid, as
#     CSV and a PNG plot, plus the derived constants as JSON;
#  2. stress-density curves of the material point under uniaxial strain at 1e3, 1e5, 1e7 1/s;
#  3. the report's plate-impact series (5.2 / 5.3): a copper flyer on 0.4 g/cm3 sand at 0.5, 1,
#     3, 5, 7 and 9 km/s through the mock host hydrocode (`ver run`, docs/host.md), Eulerian with
#     the inflow left boundary (data/decks/plate_*kms.in), the free-surface control at 1 km/s,
#     and the same six set-ups on a Lagrangian mesh; density and pressure profiles (report
#     Fig 5 style), the behind-shock density against normal stress (Fig 6 style; `ver shock`
#     on each run) and the 1 km/s comparison of set-ups and modes (Fig 4 style) as PNG, into
#     OUTPUT_DIR/plate_series/.
#     Resolution: 0.005 cm cells (Eulerian), 0.01 cm (Lagrangian); the 13 runs take about 50 s
#     on 2 cores (110 s of CPU).
# Usage: tools/main-job.sh [OUTPUT_DIR]   (default: out/)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
jobs=$(nproc 2>/dev/null || echo 2)
bash tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "${jobs}" --target ver_cli
mkdir -p "${out}"
ver=build/release/ver
"${ver}" --version > "${out}/version.txt"  # the version and commit of the tool that made out/
"${ver}" --vp-data data/VP_data params SAND > "${out}/params_SAND.json"
"${ver}" --vp-data data/VP_data hugoniot SAND --kind pte > "${out}/hugoniot_pte_SAND.csv"
"${ver}" --vp-data data/VP_data hugoniot SAND --kind solid > "${out}/hugoniot_solid_SAND.csv"
/usr/bin/python3 tools/plot_hugoniot.py "${out}/hugoniot_pte_SAND.csv" \
  "${out}/hugoniot_solid_SAND.csv" "${out}/hugoniot_SAND.png"
echo "main job: wrote ${out}/params_SAND.json, ${out}/hugoniot_pte_SAND.csv," \
  "${out}/hugoniot_solid_SAND.csv and ${out}/hugoniot_SAND.png"

# Stress-density curves of the material point under uniaxial strain (report eq. 19-21).
for rate in 1e3 1e5 1e7; do
  "${ver}" --vp-data data/VP_data point SAND --uniaxial-strain --rate "${rate}" --to-density 2.0 \
    -q > "${out}/point_${rate}.csv"
done
/usr/bin/python3 tools/plot_point.py "${out}/point_SAND.png" "${out}"/point_1e*.csv
echo "main job: wrote ${out}/point_SAND.png (uniaxial strain at 1e3, 1e5, 1e7 1/s)"

# The plate-impact series: one `ver run` per line of the list, `jobs` at a time.
series="${out}/plate_series"
rm -rf "${series}"
mkdir -p "${series}/eulerian" "${series}/lagrangian"
runs=()
for deck in plate_0p5kms plate_1kms plate_3kms plate_5kms plate_7kms plate_9kms; do
  cells=$(sed -n 's/.*cells = \([0-9]*\).*/\1/p' "data/decks/${deck}.in")
  runs+=("data/decks/${deck}.in --out ${series}/eulerian/${deck}")
  runs+=("data/decks/${deck}.in --mode lagrangian --cells $((cells / 2)) --out ${series}/lagrangian/${deck}")
done
runs+=("data/decks/plate_1kms_free.in --out ${series}/eulerian/plate_1kms_free")
start=$(date +%s)
printf '%s\n' "${runs[@]}" |
  xargs -P "${jobs}" -I{} sh -c "${ver} run {} --quiet || { echo 'main job: ver run {} failed' >&2; exit 255; }"
echo "main job: plate-impact series: ${#runs[@]} runs in $(( $(date +%s) - start )) s"
/usr/bin/python3 tools/plot_series.py "${series}" --ver "${ver}" \
  --pte "${out}/hugoniot_pte_SAND.csv"
echo "main job: wrote ${series}/ (profiles_eulerian.png, profiles_lagrangian.png, hugoniot.png," \
  "comparison_1kms.png, behind_shock.csv and the runs' profiles, tracers and summary.json)"
