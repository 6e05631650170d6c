// Tracer particles: they move with the material (the node velocity interpolated to their
// position, so in Lagrangian mode they keep their place in their cell exactly) and record the
// values of their cell at a time interval.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Moves the tracers over a step dt with the half-step velocities h.u_half on the grid
/// x_start (the node positions at the start of the step).
void move_tracers(Hydro& h, const std::vector<double>& x_start, double dt);

/// Records a history row (t, x, cell values) for every tracer when t reached the next record
/// time, or always when `force`.
void record_tracers(Hydro& h, bool force);

/// One CSV per tracer: DIR/tracer_NN.csv; `comment` ('#' lines, provenance) after the first
/// line.
void write_tracers(const Hydro& h, const std::filesystem::path& dir,
                   const std::string& comment = {});

}  // namespace ver::hydro
