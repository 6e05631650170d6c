// Text output on the host's threads (docs/host2d.md section 6): the items of a file (numbers of a
// VTK data array, rows of a CSV) are formatted in fixed chunks, each into its own buffer, on the
// host's pool, and the buffers are appended in chunk order. The chunks do not depend on the
// thread count, so the bytes are those of one pass on one thread.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

#include "driver_stub/hydro2d/cycle/host2d.hpp"

namespace ver::hydro2d {

/// Appends to `out` what format(buffer, begin, end) writes for the items [begin, end) of
/// [0, n), in chunks of `per_chunk` items (on the host's pool when it has one). format must not
/// throw and may only read shared data.
template <class Format>
void format_chunks2d(const Host2d& h, std::size_t n, std::size_t per_chunk, fmt::memory_buffer& out,
                     const Format& format) {
  if (!h.pool || n <= per_chunk) {
    format(out, std::size_t{0}, n);
    return;
  }
  const std::size_t chunks = (n + per_chunk - 1) / per_chunk;
  std::vector<fmt::memory_buffer> parts(chunks);
  h.pool->run(static_cast<int>(chunks), [&](int k) {
    const std::size_t begin = static_cast<std::size_t>(k) * per_chunk;
    format(parts[static_cast<std::size_t>(k)], begin, std::min(n, begin + per_chunk));
  });
  for (const fmt::memory_buffer& part : parts) out.append(part.data(), part.data() + part.size());
}

}  // namespace ver::hydro2d
