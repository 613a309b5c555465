#pragma once
// The transfinite (Gordon-Hall, trilinearly blended) map of one hexahedron from its six faces,
// twelve edges and eight corners (seed 001 Sec. 3.3, "transfinite interpolation hexahedra"):
//   X = (P_1 + P_2 + P_3 - P_1 P_2 - P_2 P_3 - P_3 P_1 + P_1 P_2 P_3) X,
// P_d the linear blend in x_d between the faces x_d = 0 and x_d = 1. It interpolates every
// face map, so hexes sharing a face (or an edge) meet exactly. A boundary face is a biquartic
// patch; any other face is the bilinearly blended Coons patch of its four edges, and an edge is
// a cubic Hermite curve (straight when its tangents are the chord).
#include <array>
#include <optional>

#include <Eigen/Core>

#include "biquartic/hermite_curve.hpp"
#include "meshspline/bspline_surface.hpp"

namespace meshspline::hexmesh {

// A surface patch as the map of a face of the reference cube: (u, v) = affine * (s, t, 1).
struct FacePatch {
  BSplineSurface surface;
  Eigen::Matrix<double, 2, 3> affine;
};

struct TransfiniteHex {
  std::array<Eigen::Vector3d, 8> corners;  // corner (i, j, k) of [0, 1]^3 at index i + 2 j + 4 k
  // Edge 4 d + a + 2 b runs along axis d (in increasing x_d) where the other two coordinates,
  // in increasing axis order, are a and b.
  std::array<biquartic::HermiteCurve, 12> edges;
  std::array<std::optional<FacePatch>, 6> faces;  // face 2 d + a (x_d = a); empty: Coons
};

struct MapJet {
  Eigen::Vector3d position;
  Eigen::Matrix3d jacobian;  // column d: dX/dx_d
};

MapJet evaluate(const TransfiniteHex& hex, const Eigen::Vector3d& reference);

// The straight-sided hex through eight corners (the map is then the trilinear one).
TransfiniteHex straight_hex(const std::array<Eigen::Vector3d, 8>& corners);

// The straight segment from p to q as a Hermite curve (tangents = chord).
biquartic::HermiteCurve straight_edge(const Eigen::Vector3d& p, const Eigen::Vector3d& q);

// Index of the edge along axis d through corner c (c's coordinate d ignored).
int edge_index(int d, int corner);

}  // namespace meshspline::hexmesh
