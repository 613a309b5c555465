#pragma once

namespace meshspline {

// Which knot span to evaluate in when the parameter sits exactly on an interior knot:
// kRight uses [t_i, t_{i+1}) (the usual convention), kLeft uses (t_{i-1}, t_i]. Evaluating
// both sides on each span's own polynomial is how continuity across knots is measured.
enum class KnotSide { kRight, kLeft };

}  // namespace meshspline
