#pragma once
// Parameters of evenly spaced samples over an interval, its end hit exactly (so that patches
// sharing a side sample the same points at its ends).
namespace meshspline::spline {

// The parameter at t in [0, 1] from start to end; end itself at t = 1.
inline double along(double t, double start, double end) {
  if (t == 1.0) return end;
  return start + (end - start) * t;
}

// Sample i of n >= 2 from start to end, both ends included.
inline double sample_parameter(int i, int n, double start, double end) {
  return along(i == n - 1 ? 1.0 : static_cast<double>(i) / (n - 1), start, end);
}

}  // namespace meshspline::spline
