// Progress reporting of a run: one log line every N cycles (cycle, time, step and the cell
// and reason that limited it) and, only when stdout is a terminal, a progress bar.
#pragma once

#include <cstdio>
#include <string>

#include "driver_stub/hydro/cycle/cycle.hpp"

namespace ver::hydro {

class Progress {
 public:
  /// `log` gets the lines (nullptr: none); the bar goes to stdout when `bar`.
  Progress(std::FILE* log, long every, bool bar, double tstop);
  /// After each cycle.
  void cycle(const Hydro& h, const CycleReport& r);
  /// Any other line (edits, dumps, messages); clears the bar first.
  void line(const std::string& text);
  /// Removes the bar.
  void finish();

 private:
  void draw(double t);
  std::FILE* log_;
  long every_;
  bool bar_;
  double tstop_;
  int drawn_ = -1;
};

/// True when stdout is a terminal.
bool stdout_is_terminal();

}  // namespace ver::hydro
