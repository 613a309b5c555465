#pragma once
// check_continuity of a PatchSource with a chosen cap on the side samples its second pass keeps
// waiting for their boundary's other patch (BoundarySlots), and what that pass did: for tests and
// benchmarks. See docs/checker.md.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>

#include "meshspline/continuity.hpp"

namespace meshspline::analysis {

// The cap of check_continuity(PatchSource): 64 MiB of samples, 10,168 sides of 33 samples (6.6 kB).
inline constexpr std::size_t kWaitingSidesBytes = std::size_t{64} << 20;

struct SecondPassFigures {
  std::size_t cap = 0;                 // sides allowed to wait at once
  std::size_t most_waiting = 0;        // sides waiting at once, at most
  std::size_t most_waiting_bytes = 0;  // their samples' bytes
  std::size_t partner_makes = 0;       // patches made beside another because the slots were full
};

// positions empty: no interpolation check.
ContinuityReport check_continuity(const PatchSource& patches,
                                  const std::optional<std::span<const Eigen::Vector3d>>& positions,
                                  std::span<const Eigen::Vector3d> normals,
                                  const ContinuityOptions& options, std::size_t waiting_sides_bytes,
                                  SecondPassFigures& figures);

}  // namespace meshspline::analysis
