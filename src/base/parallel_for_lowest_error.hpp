#pragma once
// oneTBB's parallel_for over 0 .. n-1 with the error a sequential loop would give: when items
// throw, the exception of the lowest index is rethrown after all have run, so the message a user
// sees does not depend on the thread count or the schedule (tbb::parallel_for rethrows whichever
// it caught first).
#include <tbb/parallel_for.h>

#include <cstddef>
#include <exception>
#include <vector>

namespace meshspline::base {

template <class Function>
void parallel_for_lowest_error(std::size_t n, const Function& function) {
  std::vector<std::exception_ptr> errors(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    try {
      function(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  });
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

}  // namespace meshspline::base
