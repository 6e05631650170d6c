#!/usr/bin/env bash
# Builds and runs every test: the release build (with the installed-package consumer test)
# the AddressSanitizer + UndefinedBehaviorSanitizer build, and the threaded tests under
# ThreadSanitizer. Installs missing Debian packages.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
for preset in release asan; do
  echo "=== ${preset}: configure, build, test"
  cmake --preset "${preset}"
  cmake --build --preset "${preset}" -j "${jobs}"
  ctest --preset "${preset}" -j "${jobs}"
done
echo "=== tsan: the threaded tests under ThreadSanitizer"
cmake --preset tsan
# only the programs of the threaded tests (the preset's filter runs the tests named *Thread*)
cmake --build --preset tsan -j "${jobs}" --target test_abi_threads test_hydro_threads \
  test_hydro2d_threads test_hydro2d_threads_state
ctest --preset tsan
echo "=== all tests passed"
