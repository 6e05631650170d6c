#include "driver_stub/hydro/output/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

namespace ver::hydro {

bool stdout_is_terminal() {
  return isatty(fileno(stdout)) != 0;
}

Progress::Progress(std::FILE* log, long every, bool bar, double tstop)
    : log_(log), every_(every), bar_(bar), tstop_(tstop) {}

void Progress::cycle(const Hydro& h, const CycleReport& r) {
  const State& s = h.state;
  if (log_ != nullptr && (s.cycle % every_ == 0 || r.attempts > 1)) {
    const int j = std::max(r.step.cell, 0);
    const std::string where =
        r.step.cell >= 0
            ? fmt::format("cell {} (x = {:.4f} cm, {})", j + 1, 0.5 * (s.x[j] + s.x[j + 1]),
                          r.step.material >= 0 ? h.materials[r.step.material].name : "void")
            : std::string("none");
    line(fmt::format("cycle {:>8d}  t {:.6e} s  dt {:.4e} s  limit {} {}{}", s.cycle, s.t,
                     r.step.dt, where, r.step.reason,
                     r.attempts > 1 ? fmt::format("  (step cut {} times)", r.attempts - 1) : ""));
  }
  if (bar_) draw(s.t);
}

void Progress::line(const std::string& text) {
  if (log_ == nullptr) return;
  if (bar_ && drawn_ >= 0 && log_ == stdout) std::fputs("\r\033[K", stdout);
  fmt::print(log_, "{}\n", text);
  std::fflush(log_);
  drawn_ = -1;
}

void Progress::draw(double t) {
  const int width = 40;
  const int filled = std::clamp(static_cast<int>(width * t / tstop_), 0, width);
  const int percent = std::clamp(static_cast<int>(100.0 * t / tstop_), 0, 100);
  if (percent == drawn_) return;
  drawn_ = percent;
  fmt::print(stdout, "\r[{}{}] {:3d}%  t = {:.4e} s", std::string(filled, '#'),
             std::string(width - filled, ' '), percent, t);
  std::fflush(stdout);
}

void Progress::finish() {
  if (bar_ && drawn_ >= 0) {
    std::fputs("\r\033[K", stdout);
    std::fflush(stdout);
  }
  drawn_ = -1;
}

}  // namespace ver::hydro
