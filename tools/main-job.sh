#!/usr/bin/env bash
# The main job on the shipped data: the PTE Hugoniot of the report's sand (VP_data row SAND)
# and the Hugoniot of its solid, as CSV and a PNG plot, plus the derived constants as JSON.
# Usage: tools/main-job.sh [OUTPUT_DIR]   (default: out/)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
bash tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc 2>/dev/null || echo 2)" --target ver_cli
mkdir -p "${out}"
ver=build/release/ver
"${ver}" --vp-data data/VP_data params SAND > "${out}/params_SAND.json"
"${ver}" --vp-data data/VP_data hugoniot SAND --kind pte > "${out}/hugoniot_pte_SAND.csv"
"${ver}" --vp-data data/VP_data hugoniot SAND --kind solid > "${out}/hugoniot_solid_SAND.csv"
/usr/bin/python3 tools/plot_hugoniot.py "${out}/hugoniot_pte_SAND.csv" \
  "${out}/hugoniot_solid_SAND.csv" "${out}/hugoniot_SAND.png"
echo "main job: wrote ${out}/params_SAND.json, ${out}/hugoniot_pte_SAND.csv," \
  "${out}/hugoniot_solid_SAND.csv and ${out}/hugoniot_SAND.png"
