#include "hexmesh/transfinite_hex.hpp"

namespace meshspline::hexmesh {
namespace {

// Linear blending functions phi_0 = 1 - t, phi_1 = t and their derivatives.
double phi(int a, double t) {
  return a == 0 ? 1 - t : t;
}
double dphi(int a) {
  return a == 0 ? -1 : 1;
}

int bit(int corner, int d) {
  return (corner >> d) & 1;
}

// The two axes other than d, increasing.
std::array<int, 2> other_axes(int d) {
  return {d == 0 ? 1 : 0, d == 2 ? 1 : 2};
}

struct FaceJet {
  Eigen::Vector3d value;
  Eigen::Vector3d ds;
  Eigen::Vector3d dt;
};

// Face 2 d + a at (s, t): its patch, or the Coons patch of its four edges
//   C = sum_b phi_b(t) E_{e1,b}(s) + sum_b phi_b(s) E_{e2,b}(t) - sum_{b,c} phi_b(s) phi_c(t) V_bc.
FaceJet face_jet(const TransfiniteHex& hex, int face, double s, double t) {
  const int d = face / 2;
  const int a = face % 2;
  if (const std::optional<FacePatch>& patch = hex.faces[static_cast<std::size_t>(face)]) {
    const Eigen::Vector2d uv = patch->affine * Eigen::Vector3d(s, t, 1);
    const SurfacePartials p = patch->surface.derivatives(uv.x(), uv.y(), 1, 1);
    return {p(0, 0), p(1, 0) * patch->affine(0, 0) + p(0, 1) * patch->affine(1, 0),
            p(1, 0) * patch->affine(0, 1) + p(0, 1) * patch->affine(1, 1)};
  }
  const auto [e1, e2] = other_axes(d);
  FaceJet jet{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int b = 0; b < 2; ++b) {
    const biquartic::HermiteCurve& along_s =
        hex.edges[static_cast<std::size_t>(edge_index(e1, (a << d) | (b << e2)))];
    const biquartic::HermiteCurve& along_t =
        hex.edges[static_cast<std::size_t>(edge_index(e2, (a << d) | (b << e1)))];
    jet.value += phi(b, t) * along_s.position(s) + phi(b, s) * along_t.position(t);
    jet.ds += phi(b, t) * along_s.derivative(s, 1) + dphi(b) * along_t.position(t);
    jet.dt += dphi(b) * along_s.position(s) + phi(b, s) * along_t.derivative(t, 1);
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector3d& v =
          hex.corners[static_cast<std::size_t>((a << d) | (b << e1) | (c << e2))];
      jet.value -= phi(b, s) * phi(c, t) * v;
      jet.ds -= dphi(b) * phi(c, t) * v;
      jet.dt -= phi(b, s) * dphi(c) * v;
    }
  }
  return jet;
}

}  // namespace

int edge_index(int d, int corner) {
  const auto [e1, e2] = other_axes(d);
  return 4 * d + bit(corner, e1) + 2 * bit(corner, e2);
}

biquartic::HermiteCurve straight_edge(const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  return {p, q - p, q, q - p};
}

TransfiniteHex straight_hex(const std::array<Eigen::Vector3d, 8>& corners) {
  TransfiniteHex hex;
  hex.corners = corners;
  for (int d = 0; d < 3; ++d) {
    for (int c = 0; c < 8; ++c) {
      if (bit(c, d) == 0) {
        hex.edges[static_cast<std::size_t>(edge_index(d, c))] = straight_edge(
            corners[static_cast<std::size_t>(c)], corners[static_cast<std::size_t>(c | (1 << d))]);
      }
    }
  }
  return hex;
}

MapJet evaluate(const TransfiniteHex& hex, const Eigen::Vector3d& x) {
  MapJet jet{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()};
  for (int d = 0; d < 3; ++d) {
    const auto [e1, e2] = other_axes(d);
    for (int a = 0; a < 2; ++a) {
      // Face term P_d: phi_a(x_d) F_{d,a}(x_e1, x_e2).
      const FaceJet f = face_jet(hex, 2 * d + a, x(e1), x(e2));
      jet.position += phi(a, x(d)) * f.value;
      jet.jacobian.col(d) += dphi(a) * f.value;
      jet.jacobian.col(e1) += phi(a, x(d)) * f.ds;
      jet.jacobian.col(e2) += phi(a, x(d)) * f.dt;
      // Edge term P_e1 P_e2: phi_a(x_e1) phi_b(x_e2) E_{d,a,b}(x_d), subtracted.
      for (int b = 0; b < 2; ++b) {
        const biquartic::HermiteCurve& edge =
            hex.edges[static_cast<std::size_t>(edge_index(d, (a << e1) | (b << e2)))];
        const Eigen::Vector3d e = edge.position(x(d));
        jet.position -= phi(a, x(e1)) * phi(b, x(e2)) * e;
        jet.jacobian.col(d) -= phi(a, x(e1)) * phi(b, x(e2)) * edge.derivative(x(d), 1);
        jet.jacobian.col(e1) -= dphi(a) * phi(b, x(e2)) * e;
        jet.jacobian.col(e2) -= phi(a, x(e1)) * dphi(b) * e;
      }
    }
  }
  // Corner term P_1 P_2 P_3: the trilinear interpolant of the corners.
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d& v = hex.corners[static_cast<std::size_t>(c)];
    const Eigen::Vector3d w(phi(bit(c, 0), x(0)), phi(bit(c, 1), x(1)), phi(bit(c, 2), x(2)));
    jet.position += w.prod() * v;
    jet.jacobian.col(0) += dphi(bit(c, 0)) * w(1) * w(2) * v;
    jet.jacobian.col(1) += w(0) * dphi(bit(c, 1)) * w(2) * v;
    jet.jacobian.col(2) += w(0) * w(1) * dphi(bit(c, 2)) * v;
  }
  return jet;
}

}  // namespace meshspline::hexmesh
