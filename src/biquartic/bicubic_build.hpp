#pragma once
// --method bicubic: seed 001 Sec. 4.2 on a quad mesh, open or closed. Per edge the
// bicubic_curve.hpp curve with its linear normal, then one bicubic Hermite patch per face
// whose twists make N . CBD = 0 along the sides (4.83-4.85) as far as they can: with linear
// normals the two sides at a corner fix n . twist differently in general, so G1 is met only
// approximately (the least-squares residual is reported).
#include <Eigen/Core>
#include <span>

#include "biquartic/biquartic_build.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline::biquartic {

// Throws InputError naming the edge where the normals at its ends are parallel but not
// orthogonal to it (Sec. 4.2's degenerate case), and for non-quad faces.
BiquarticBuild build_bicubic(const PolyMesh& mesh, std::span<const Eigen::Vector3d> vertex_normals);

}  // namespace meshspline::biquartic
