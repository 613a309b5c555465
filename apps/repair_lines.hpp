#pragma once
// What repair() did, as `repair`, `info --repair` and `build --repair` print it.
#include <string>
#include <vector>

#include "meshspline/mesh_repair.hpp"

namespace meshspline::cli {

// One line per repair with its count ("merged 12 coincident vertices (...)"), or
// "nothing to repair".
inline std::vector<std::string> repair_lines(const RepairResult& repaired) {
  if (repaired.actions.empty()) return {"nothing to repair"};
  return repaired.actions;
}

}  // namespace meshspline::cli
