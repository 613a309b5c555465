#pragma once
// Normal and tangent vectors at a vertex (seed 000, Sec. 4): the first-order structural
// derivatives. Tangent V_i is the derivative of the spanning curve of edge i at the vertex, so
// the patches around the vertex are G1 there exactly when every V_i is orthogonal to N.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "coons/vertex_star.hpp"

namespace meshspline::coons {

enum class TangentMethod {
  spread,      // the star's corner angles, scaled to 2 pi, laid out around N and turned to fit
               // the projected edges (docs/coons.md, "Where we depart")
  classic,     // Eq. 10: project each edge onto the tangent plane of N
  revolution,  // Sec. 4, Fig. 8-9: project edges along the "circle" direction with N-hat
};

// Length of V_i. Eq. 10 gives the length of the projected edge, which on a circle through v and
// v_i is shorter than the chord by the cosine of half the turning angle; Eq. 11 then implies a
// normal curvature 2 (T_i . N) / |V_i|^2 above that of the circle. With the chord length
// |v_i - v| the curvature Eq. 11 implies is exactly that of the circle tangent to the plane of N
// at v through v_i.
enum class TangentLength {
  projection,  // Eq. 10 as printed
  chord,       // |V_i| = |v_i - v|, direction as of the method
};

struct TangentOptions {
  TangentMethod method = TangentMethod::spread;
  double revolution_threshold = 0.5;  // h of Sec. 4: edges with |[[T_i]] . l| > h use N-hat
  TangentLength length = TangentLength::chord;
};

struct VertexFrame {
  Eigen::Vector3d normal;                 // unit
  std::vector<Eigen::Vector3d> tangents;  // V_i, one per edge, each orthogonal to normal
};

// Sec. 4 normal formula N = [[sum_i (v_i - v) x (v_{i+1} - v)]], or the prescribed normal.
// Throws InputError if the star has fewer than 3 edges or the normal is undefined.
Eigen::Vector3d vertex_normal(const VertexStar& star);

// N and V_i. The spread tangents keep the star's own corner angles in proportion, so a star that
// its normal's plane sees edge-on is not squeezed (docs/coons.md, "Shape"). The revolution
// method applies at valence 4 only (as in the paper), and only where the edges along l are one
// opposite pair (the circle of Fig. 9); elsewhere, and where N-hat or the direction l is
// undefined, it falls back to Eq. 10. Every tangent lies in the plane of N, so G1 holds exactly.
// Where the classic or revolution tangents fold (one vanishes, or two consecutive ones are not
// strictly counter-clockwise within (0, pi): a saddle-like star or a corner near pi, projected
// edges that wind around N other than once), the spread ones with chord lengths. Throws
// InputError if N points against the star's orientation (against the corner normals weighted by
// their angles: a flipped normal, or faces folded over at the vertex) where the spread tangents
// are used, or if even they fold (a corner of half the star's total angle or more).
VertexFrame vertex_frame(const VertexStar& star, const TangentOptions& options);

// Orthonormal basis (e1, e2) of the tangent plane: e1 along the tangent, e2 = N x e1.
Eigen::Matrix<double, 3, 2> tangent_plane_basis(const Eigen::Vector3d& normal,
                                                const Eigen::Vector3d& tangent);

}  // namespace meshspline::coons
