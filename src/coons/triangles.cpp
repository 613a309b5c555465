#include "meshspline/triangles.hpp"

#include <string>

#include "meshspline/error.hpp"

namespace meshspline {

Triangles triangles_named(std::string_view name, std::string_view option) {
  if (name == "paired") return Triangles::kPaired;
  if (name == "split") return Triangles::kSplit;
  throw InputError(std::string(option) + " must be paired or split, not '" + std::string(name) +
                   "'");
}

}  // namespace meshspline
