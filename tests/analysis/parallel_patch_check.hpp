#pragma once
// oneTBB work for a test source's patch(): the patch's partials of order (2, 2) evaluated on a
// grid in a tbb::parallel_for, as a source reading patches from a file might check them, with a
// count of the checks begun on a thread while it was inside another (which a reader that
// isolates its calls to the source never lets happen).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <atomic>
#include <cstddef>
#include <string>

#include "meshspline/bspline_surface.hpp"
#include "meshspline/error.hpp"

namespace meshspline::testing {

// How many times to repeat a check on many threads to meet a schedule that would break a bound:
// once under AddressSanitizer, whose pass looks for memory errors and runs about 15 times slower.
inline int schedule_runs(int runs) {
#if defined(__SANITIZE_ADDRESS__)
  return runs > 0 ? 1 : 0;
#else
  return runs;
#endif
}

class ParallelPatchCheck {
 public:
  // grid x grid points, one task each; the more work, the likelier a waiting thread is handed
  // other tasks.
  explicit ParallelPatchCheck(int grid) : grid_(grid) {}

  // Throws InputError naming the patch where a partial is not finite.
  void operator()(const BSplineSurface& s, std::size_t patch) const {
    static thread_local bool inside = false;
    if (inside) ++begun_inside_another_;
    const bool outermost = !inside;
    inside = true;
    const int n = grid_;
    tbb::parallel_for(
        tbb::blocked_range<int>(0, n * n, 1),
        [&](const tbb::blocked_range<int>& range) {
          for (int k = range.begin(); k != range.end(); ++k) {
            const double u = s.u_start() + (s.u_end() - s.u_start()) * (k / n) / (n - 1);
            const double v = s.v_start() + (s.v_end() - s.v_start()) * (k % n) / (n - 1);
            if (!s.derivatives(u, v, 2, 2)(2, 2).allFinite())
              throw InputError("patch " + std::to_string(patch) + " is not finite");
          }
        },
        tbb::simple_partitioner());
    if (outermost) inside = false;
  }

  int begun_inside_another() const { return begun_inside_another_; }

 private:
  int grid_;
  mutable std::atomic<int> begun_inside_another_ = 0;
};

}  // namespace meshspline::testing
