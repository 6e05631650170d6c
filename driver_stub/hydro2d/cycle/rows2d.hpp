// Threads over blocks of rows (docs/host2d.md section 3): the cycle's per-cell and per-node
// loops run on chunks of kRowsPerChunk consecutive rows, on the host's pool of threads when it
// has one. The chunks are the same for every thread count and every cell or node is computed
// from its own inputs only (node forces are gathered from the node's cells in a fixed order,
// sums over the mesh are added chunk by chunk in chunk order), so the results are bit for bit
// those of one thread.
#pragma once

#include <algorithm>
#include <functional>

#include "driver_stub/hydro/cycle/block_pool.hpp"
#include "driver_stub/hydro2d/cycle/host2d.hpp"

namespace ver::hydro2d {

inline constexpr int kRowsPerChunk = 4;

/// The number of chunks of `rows` rows.
inline int row_chunks(int rows) {
  return (rows + kRowsPerChunk - 1) / kRowsPerChunk;
}

/// Runs job(chunk, first_row, end_row) for every chunk of `rows` rows.
template <class Job>
void for_row_chunks(const Host2d& h, int rows, const Job& job) {
  const int n = row_chunks(rows);
  const std::function<void(int)> chunk = [&](int k) {
    job(k, k * kRowsPerChunk, std::min(rows, (k + 1) * kRowsPerChunk));
  };
  if (h.pool) {
    h.pool->run(n, chunk);
  } else {
    for (int k = 0; k < n; ++k) chunk(k);
  }
}

/// The first failure of the chunks (in chunk order, i.e. the lowest row), cleared after.
inline Failure2d first_failure(std::vector<Failure2d>& chunks) {
  Failure2d first;
  for (Failure2d& f : chunks) {
    if (f.failed && !first.failed) first = f;
    f = Failure2d{};
  }
  return first;
}

}  // namespace ver::hydro2d
