#pragma once
// A loop over [0, n) cut into blocks and handed to oneTBB's threads, for loops whose
// iterations each write only their own slot: the result is the same, bit for bit, for any
// number of threads and any cut.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

namespace meshspline::clough_tocher {

// Below this many indices a loop runs on the calling thread: handing out the blocks costs more
// than it saves (measured: docs/clough-tocher.md, "Against scipy").
constexpr std::size_t kParallelFrom = 512;
constexpr std::size_t kBlock = 512;

// block(begin, end) for consecutive blocks covering [0, n), on several threads from
// kParallelFrom indices on.
template <class Block>
void for_each_block(std::size_t n, const Block& block) {
  if (n < kParallelFrom) {
    if (n > 0) block(std::size_t{0}, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kBlock),
                    [&](const tbb::blocked_range<std::size_t>& r) { block(r.begin(), r.end()); });
}

}  // namespace meshspline::clough_tocher
