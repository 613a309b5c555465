#pragma once
// Patches moved by an offset. A mesh far from the origin spends on its offset the digits a
// construction needs (moved 1e6 from it, torus_10x8's g2 surface had G1 5e-8 rad and G2 3.6e-6
// instead of 1.5e-13 and 6e-12), so the builders work on the mesh moved to its local origin
// (mesh::local_origin, PolyMesh::moved) and move their patches back with these.
#include <Eigen/Core>
#include <memory>

#include "meshspline/patch_set.hpp"
#include "meshspline/patch_source.hpp"

namespace meshspline::spline {

void move_patches(PatchSet& patches, const Eigen::Vector3d& offset);

// The patches of `source`, each moved by offset (`source` itself for a zero offset).
std::unique_ptr<PatchSource> moved_patches(std::unique_ptr<PatchSource> source,
                                           const Eigen::Vector3d& offset);

}  // namespace meshspline::spline
