// The remap's scratch (allocated once per remap call) and the indexing of a split sweep: a
// sweep runs along the lines of the mesh (rows for r, columns for z); position p of a line is
// its p-th cell, and its faces are p = 0 .. length.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "driver_stub/hydro/cycle/block_pool.hpp"
#include "driver_stub/hydro/materials/material.hpp"
#include "driver_stub/hydro2d/cycle/state2d.hpp"
#include "driver_stub/hydro2d/remap/trace_discard.hpp"

namespace ver::hydro2d {

struct Axis {
  bool along_r = true;
  int nr = 0, nz = 0;
  int lines() const { return along_r ? nz : nr; }
  int length() const { return along_r ? nr : nz; }
  int cell(int line, int p) const { return along_r ? line * nr + p : p * nr + line; }
  /// Index into the swept volumes of this direction (dv_r: j (nr + 1) + i; dv_z: j nr + i).
  int face(int line, int p) const { return along_r ? line * (nr + 1) + p : p * nr + line; }
};

/// A sweep's lines are handed out in chunks of this many (the same for every thread count).
inline constexpr int kLinesPerChunk = 4;

inline int line_chunks(int lines) {
  return (lines + kLinesPerChunk - 1) / kLinesPerChunk;
}

/// Runs job(chunk, first_line, end_line) for every chunk of `lines` lines, on the pool when
/// there is one. A job writes only its lines' cells and faces (and its chunk's sums).
template <class Job>
void for_line_chunks(hydro::BlockPool* pool, int lines, const Job& job) {
  const int n = line_chunks(lines);
  const std::function<void(int)> chunk = [&](int k) {
    job(k, k * kLinesPerChunk, std::min(lines, (k + 1) * kLinesPerChunk));
  };
  if (pool != nullptr) {
    pool->run(n, chunk);
  } else {
    for (int k = 0; k < n; ++k) chunk(k);
  }
}

/// Runs job(chunk, first_row, end_row) for every chunk of kLinesPerChunk of `rows` rows of
/// cells or nodes (rows along r: the remap's per-cell and per-node loops outside the sweeps'
/// lines), on the pool when there is one.
template <class Job>
void for_rows(hydro::BlockPool* pool, int rows, const Job& job) {
  for_line_chunks(pool, rows, job);
}

/// What the cells or nodes of one chunk add to the balance and the remap's counters: each
/// chunk sums into its own, and the chunks are added in chunk order (the same sums on any
/// thread count).
struct ChunkSums2d {
  double mass_removed = 0.0, energy_removed = 0.0;
  double mass_in = 0.0, energy_in = 0.0, mass_out = 0.0, energy_out = 0.0;
  double ke_loss = 0.0, ke_returned = 0.0, most_negative = 0.0;
  long first_order_faces = 0;
  DiscardSums discards;
};

/// One material's sums of a sweep.
struct MaterialSums {
  std::vector<double> face_vol;             // signed volume flux per face (towards +r or +z), cm3
  std::vector<double> vol, mass, e, s, xv;  // extensive sums per cell (e: M e; s: V s)
};

struct Remap2dWork {
  std::vector<double> dv_r, dv_z;  // swept volumes of the r faces and the z faces
  std::vector<double> v_cur;       // the cells' volumes between the sweeps
  std::vector<double> face_mass;   // total mass flux per face of the current sweep
  std::vector<MaterialSums> mats;
  // the node momentum (remap_momentum2d.hpp): masses, momenta and the kinetic-energy sums
  std::vector<double> node_mass, pr, pz, node_ke;
  long first_order_faces = 0;       // faces the safeguard set to donor cell
  DiscardSums discards;             // the last sweep's (trace_discard.hpp)
  std::vector<ChunkSums2d> chunks;  // one per chunk of a loop
  Remap2dWork() = default;
  Remap2dWork(const State2d& s, const std::vector<hydro::Material>& materials);
  /// Sizes the arrays for s and materials (kept when they fit: a host reuses one work across
  /// its remaps; every array is written before it is read) and zeroes the counters.
  void prepare(const State2d& s, const std::vector<hydro::Material>& materials);
  /// `n` zeroed chunk sums.
  std::vector<ChunkSums2d>& chunk_sums(int n);
};

/// The shift of face p of a line along the sweep's coordinate that sweeps the volume dv
/// (axisymmetric r faces: pi ((r + w)^2 - r^2) dz = dv). False when the face would cross
/// the axis.
bool face_shift(const RzMesh& mesh, const Axis& axis, int line, int p, double dv, double& w);

}  // namespace ver::hydro2d
