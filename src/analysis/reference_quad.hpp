#pragma once
// The input face a patch stands on, as the quad its fidelity is measured against, and its size h
// (docs/measuring-smoothness.md, "Shape").
#include <Eigen/Core>
#include <array>

#include "analysis/bilinear_quad.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::analysis {

// The patch's own corner points, corner k as in PatchSide.
std::array<Eigen::Vector3d, 4> surface_corners(const BSplineSurface& surface);

// The largest distance between two corners of the patch's input face when Patch::face is valid
// and mesh is given, otherwise between the patch's corner points. A patch whose four corners
// are all input vertices stands on the quad they make (an input quad, or two input triangles
// the Coons quadrangulation paired): the largest distance between its corner points.
double face_size(const Patch& patch, const std::array<Eigen::Vector3d, 4>& corners,
                 const PolygonSoup* mesh);

// With the input mesh and Patch::face (or Patch::face_corners, which stand for the face where
// the quadrangulation flipped a cap's edge; face_size too): a patch whose 4 corners are the 4
// vertices of its quad face gets the bilinear patch of those vertices; a patch with exactly one
// corner an input vertex v of its face and the others added (an n-gon's or a split quad's sub-quad,
// Sec. 5.1 of seed 000: (v_i, m_i, centre, m_{i-1})) gets (v, the midpoint of the face's edge after
// v, the face's centroid, the midpoint of the edge before v), wherever the method put its own
// points. Any other patch gets the bilinear patch of its own corners.
BilinearQuad reference_quad(const Patch& patch, const std::array<Eigen::Vector3d, 4>& corners,
                            const PolygonSoup* mesh);

}  // namespace meshspline::analysis
