#pragma once
// The checker's shape line (meshspline/shape.hpp) on stdout and its warning on stderr, as check
// and build print them.
#include <iostream>

#include "meshspline/shape.hpp"

namespace meshspline::cli {

inline void print_shape(const ShapeReport& shape) {
  std::cout << "  " << shape_summary(shape) << '\n';
  if (const std::optional<std::string> warning = shape_warning(shape))
    std::cerr << "meshspline: warning: " << *warning << '\n';
}

}  // namespace meshspline::cli
