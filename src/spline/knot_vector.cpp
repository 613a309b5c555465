#include "spline/knot_vector.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"

namespace meshspline::spline {

namespace {

[[noreturn]] void fail(std::string_view what, const std::string& message) {
  throw InputError(std::string(what) + ": " + message);
}

}  // namespace

void validate_knot_vector(std::span<const double> knots, int degree, std::size_t count,
                          std::string_view what) {
  if (degree < 0 || degree > kMaxDegree) {
    fail(what, "degree " + std::to_string(degree) + " is outside the supported range 0.." +
                   std::to_string(kMaxDegree));
  }
  const auto p = static_cast<std::size_t>(degree);
  if (count < p + 1) {
    fail(what, std::to_string(count) + " control points are too few for degree " +
                   std::to_string(degree) + " (need at least " + std::to_string(p + 1) + ")");
  }
  if (knots.size() != count + p + 1) {
    fail(what, std::to_string(knots.size()) + " knots given, but " + std::to_string(count) +
                   " control points of degree " + std::to_string(degree) + " need " +
                   std::to_string(count + p + 1));
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) fail(what, "knot " + std::to_string(i) + " is not finite");
  }
  std::size_t run_start = 0;
  for (std::size_t i = 1; i <= knots.size(); ++i) {
    if (i < knots.size() && knots[i] < knots[i - 1]) {
      std::ostringstream message;
      message.precision(17);
      message << "knots must be non-decreasing, but knot " << i << " (" << knots[i]
              << ") is less than knot " << i - 1 << " (" << knots[i - 1] << ")";
      fail(what, message.str());
    }
    if (i == knots.size() || knots[i] != knots[run_start]) {
      if (i - run_start > p + 1) {
        std::ostringstream message;
        message.precision(17);
        message << "knot " << knots[run_start] << " (indices " << run_start << ".." << i - 1
                << ") is repeated " << i - run_start << " times, more than degree + 1 = " << p + 1;
        fail(what, message.str());
      }
      run_start = i;
    }
  }
  if (!(knots[p] < knots[count])) {
    fail(what, "empty parameter domain [knot " + std::to_string(p) + ", knot " +
                   std::to_string(count) + "]");
  }
}

}  // namespace meshspline::spline
