#pragma once
// A per-thread memo of a value computed from a spline space (degree, knots): the kernel's
// Greville collocation factors and degree-elevation matrices are reused across the many
// splines of seed 000 that share the same few spaces. A cached value is the one that would be
// recomputed, so results depend neither on the cache nor on the thread count.
#include <cstddef>
#include <utility>
#include <vector>

namespace meshspline::spline {

// The value for the key (degree, knots, extra), `extra` being any further integer the value
// depends on (0 if none); make() computes it on a miss. The reference stays valid until the
// next lookup of the same Value type on this thread.
template <typename Value, typename Make>
const Value& recent_spaces_lookup(int degree, const std::vector<double>& knots, int extra,
                                  const Make& make) {
  struct Entry {
    int degree;
    std::vector<double> knots;
    int extra;
    Value value;
  };
  constexpr std::size_t kCapacity = 16;
  thread_local std::vector<Entry> cache;
  thread_local std::size_t next_slot = 0;
  for (const Entry& entry : cache) {
    if (entry.degree == degree && entry.extra == extra && entry.knots == knots) return entry.value;
  }
  Entry entry{degree, knots, extra, make()};
  if (cache.size() < kCapacity) return cache.emplace_back(std::move(entry)).value;
  Entry& slot = cache[next_slot];
  next_slot = (next_slot + 1) % kCapacity;
  slot = std::move(entry);
  return slot.value;
}

}  // namespace meshspline::spline
