// Wall-clock accounting of the host's per-block work: the VER hooks (per hook) and the host
// materials' EOS and strength calls (per material). Measured around whole block calls (two
// clock reads per call, none per cell); the figures go into timing.json, never into a test.
#pragma once

#include <time.h>

#include <array>
#include <chrono>

#include "driver_stub/hydro/cycle/state.hpp"

namespace ver::hydro {

/// CPU time of the whole process (every thread), s.
inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Time spent in one kind of block call (wall, and the process's CPU time, which other jobs on
/// the machine disturb far less), the calls and the cells they covered.
struct WallClock {
  double seconds = 0.0;
  double cpu_seconds = 0.0;
  long calls = 0;
  long cells = 0;
  double ns_per_cell() const {
    return cells > 0 ? 1e9 * seconds / static_cast<double>(cells) : 0.0;
  }
};

/// Adds the wall and CPU time of its own lifetime, one call and `cells` cells to a WallClock.
class ScopedClock {
 public:
  ScopedClock(WallClock& clock, long cells)
      : clock_(clock),
        cells_(cells),
        cpu_start_(process_cpu_seconds()),
        start_(std::chrono::steady_clock::now()) {}
  ~ScopedClock() {
    clock_.seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    clock_.cpu_seconds += process_cpu_seconds() - cpu_start_;
    ++clock_.calls;
    clock_.cells += cells_;
  }
  ScopedClock(const ScopedClock&) = delete;
  ScopedClock& operator=(const ScopedClock&) = delete;

 private:
  WallClock& clock_;
  long cells_;
  double cpu_start_;
  std::chrono::steady_clock::time_point start_;
};

/// The VER hooks a host calls per cycle (and EOSVES at set-up).
struct HookClocks {
  WallClock verdrv, verswp, eosvev, eosves, versto;
};

/// The host materials' block calls, per material index.
struct HostClocks {
  std::array<WallClock, kMaxMaterials> eos{};       // Mie-Grueneisen / ideal-gas energy form
  std::array<WallClock, kMaxMaterials> strength{};  // Steinberg-Guinan update and shear modulus
};

}  // namespace ver::hydro
