#include "biquartic/idw_patch.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace meshspline::biquartic {

namespace {

enum Side { kSouth = 0, kEast = 1, kNorth = 2, kWest = 3 };

// Side k in the reference square: which coordinate runs along it, the gradient of its
// distance d_k, and the sign of its curve's parameter against the counter-clockwise direction.
bool runs_along_u(int k) {
  return k == kSouth || k == kNorth;
}
Eigen::Vector2d distance_gradient(int k) {
  static const Eigen::Vector2d g[4] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
  return g[k];
}
double counter_clockwise_sign(int k) {
  return k == kSouth || k == kEast ? 1.0 : -1.0;
}
// The curve parameter (0 or 1) at which side k ends, counter-clockwise.
int counter_clockwise_end(int k) {
  return k == kSouth || k == kEast ? 1 : 0;
}

std::array<double, 4> distances(double u, double v) {
  return {v, 1 - u, 1 - v, u};
}

const IdwEdge& edge_of(const IdwSides& s, int k) {
  const IdwEdge* e[4] = {&s.south, &s.east, &s.north, &s.west};
  return *e[k];
}

// (X(x) - X(end)) / (x - end) for end 0 or 1, without cancellation (a polynomial in x).
Eigen::Vector3d divided_difference(const HermiteCurve& c, double x, int end) {
  if (end == 0)
    return x * (3 - 2 * x) * (c.p1 - c.p0) + (1 - x) * (1 - x) * c.t0 + x * (x - 1) * c.t1;
  return (x - 1) * (1 + 2 * x) * (c.p0 - c.p1) + x * (x - 1) * c.t0 + x * x * c.t1;
}

// The edge function E_k = X(s) + d w(s) of side k (4.64) and what its derivatives need.
struct EdgeFunction {
  double s = 0;
  Eigen::Vector3d x, dx, w, dw;  // X(s), X'(s), w(s), w'(s)

  Eigen::Vector3d value(double d) const { return x + d * w; }
  // (dE/du, dE/dv) at distance d.
  std::array<Eigen::Vector3d, 2> gradient(int k, double d) const {
    const Eigen::Vector3d along = dx + d * dw;
    const Eigen::Vector2d g = distance_gradient(k);
    return runs_along_u(k) ? std::array<Eigen::Vector3d, 2>{along + g.x() * w, g.y() * w}
                           : std::array<Eigen::Vector3d, 2>{g.x() * w, along + g.y() * w};
  }
};

EdgeFunction edge_function(const IdwEdge& edge, int k, double u, double v) {
  EdgeFunction f;
  f.s = runs_along_u(k) ? u : v;
  f.x = edge.curve.derivative(f.s, 0);
  f.dx = edge.curve.derivative(f.s, 1);
  const Eigen::Vector3d ddx = edge.curve.derivative(f.s, 2);
  const EdgeNormal n = edge_normal(edge, f.s);
  // w = N x (counter-clockwise tangent): S_u x S_v = t x w points along N (4.61-4.62).
  const double sign = counter_clockwise_sign(k);
  f.w = sign * n.value.cross(f.dx);
  f.dw = sign * (n.derivative.cross(f.dx) + n.value.cross(ddx));
  return f;
}

}  // namespace

IdwEdge reversed(const IdwEdge& edge) {
  return {reversed(edge.curve), edge.n1, edge.n0};
}

EdgeNormal edge_normal(const IdwEdge& edge, double x) {
  const Eigen::Vector3d t = edge.curve.derivative(x, 1);
  const Eigen::Vector3d dt = edge.curve.derivative(x, 2);
  const Eigen::Vector3d m = (1 - x) * edge.n0 + x * edge.n1;  // (4.59)
  const Eigen::Vector3d dm = edge.n1 - edge.n0;
  const double tt = t.squaredNorm();
  const double a = m.dot(t) / tt;
  const double da = (dm.dot(t) + m.dot(dt)) / tt - 2 * m.dot(t) * t.dot(dt) / (tt * tt);
  const Eigen::Vector3d p = m - a * t;  // projection to the plane normal to X' (4.60)
  const Eigen::Vector3d dp = dm - da * t - a * dt;
  const double length = p.norm();
  const Eigen::Vector3d n = p / length;
  return {n, (dp - n * n.dot(dp)) / length};
}

double idw_edge_defect(const IdwEdge& edge) {
  double defect = 1;
  constexpr int kSamples = 128;
  for (int i = 0; i <= kSamples; ++i) {
    const double x = double(i) / kSamples;
    const Eigen::Vector3d t = edge.curve.derivative(x, 1);
    const Eigen::Vector3d m = (1 - x) * edge.n0 + x * edge.n1;
    const double tm = t.norm() * m.norm();
    defect = std::min(defect, tm > 0 ? t.cross(m).norm() / tm : 0.0);
  }
  return defect;
}

IdwPatch::IdwPatch(const IdwSides& sides) : sides_(sides) {
}

IdwJet IdwPatch::jet(double u, double v) const {
  if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1))
    throw std::out_of_range("IDW patch evaluated outside [0, 1]^2 at (" + std::to_string(u) + ", " +
                            std::to_string(v) + ")");
  const std::array<double, 4> d = distances(u, v);
  std::array<EdgeFunction, 4> e;
  for (int k = 0; k < 4; ++k) e[k] = edge_function(edge_of(sides_, k), k, u, v);

  const double m = *std::min_element(d.begin(), d.end());
  if (m == 0) {
    // On a side (W_k = 1 there with zero derivatives) or a corner (one-sided partials).
    int along_u = -1, along_v = -1;
    for (int k = 0; k < 4; ++k) {
      if (d[k] != 0) continue;
      if (runs_along_u(k) || along_u < 0) along_u = k;
      if (!runs_along_u(k) || along_v < 0) along_v = k;
    }
    return {e[along_u].value(0), e[along_u].gradient(along_u, 0)[0],
            e[along_v].gradient(along_v, 0)[1]};
  }

  // q_k = m / d_k in [0, 1], W_k = q_k^2 / Q (4.57, mu = 2).
  std::array<double, 4> q, w;
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += (q[k] = m / d[k]) * q[k];
  for (int k = 0; k < 4; ++k) w[k] = q[k] * q[k] / sum;

  IdwJet jet{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int k = 0; k < 4; ++k) {
    jet.point += w[k] * e[k].value(d[k]);
    const auto g = e[k].gradient(k, d[k]);
    jet.su += w[k] * g[0];
    jet.sv += w[k] * g[1];
  }
  const auto subtract = [&](const Eigen::Vector2d& gradient, const Eigen::Vector3d& term) {
    jet.su -= 2 * gradient.x() * term;
    jet.sv -= 2 * gradient.y() * term;
  };
  const double sum2 = sum * sum;
  for (int b = 0; b < 4; ++b) {
    // Corner b, where side a = b - 1 ends and side b starts (counter-clockwise).
    const int a = (b + 3) % 4;
    const int end_a = counter_clockwise_end(a), end_b = 1 - counter_clockwise_end(b);
    const double eps_a = end_a == 0 ? 1 : -1, eps_b = end_b == 0 ? 1 : -1;
    // s_a - end_a = eps_a d_b, s_b - end_b = eps_b d_a, so E_a - E_b = d_b X + d_a Y.
    const Eigen::Vector3d x =
        eps_a * divided_difference(edge_of(sides_, a).curve, e[a].s, end_a) - e[b].w;
    const Eigen::Vector3d y =
        e[a].w - eps_b * divided_difference(edge_of(sides_, b).curve, e[b].s, end_b);
    // W_a W_b (grad d_a / d_a - grad d_b / d_b) (d_b X + d_a Y)
    const double ww = q[a] * q[a] * q[b] * q[b] / sum2;
    const double ww_ba = q[a] * q[a] * q[a] * q[b] / sum2;  // W_a W_b d_b / d_a
    const double ww_ab = q[a] * q[b] * q[b] * q[b] / sum2;  // W_a W_b d_a / d_b
    subtract(distance_gradient(a), ww_ba * x + ww * y);
    subtract(distance_gradient(b), -(ww * x + ww_ab * y));
  }
  for (const auto [a, c] : {std::array<int, 2>{kSouth, kNorth}, std::array<int, 2>{kEast, kWest}}) {
    const Eigen::Vector3d difference = e[a].value(d[a]) - e[c].value(d[c]);
    const double ww = q[a] * q[a] * q[c] * q[c] / sum2;
    subtract(distance_gradient(a), (ww / d[a]) * difference);
    subtract(distance_gradient(c), -(ww / d[c]) * difference);
  }
  return jet;
}

}  // namespace meshspline::biquartic
