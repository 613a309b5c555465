#include "coons/edge_end_conditions.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "coons/g2_vertex_condition.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Relative threshold below which a singular value of a compatibility system counts as zero.
constexpr double kRankThreshold = 1e-10;
// Smallest change of a solvability condition per unit change of a proposal that counts.
constexpr double kDependenceThreshold = 1e-8;

// sigma~_{I',T}(w) of Sec. 6.2: the coordinates of w in the orthogonal pair (I', T); the normal
// part of w is ignored.
Vector2d plane_coordinates(const EdgeEnd& end, const Vector3d& w) {
  const Vector3d& along = end.spanning[1];
  const Vector3d& across = end.normal_cross[0];
  return {w.dot(along) / along.squaredNorm(), w.dot(across) / across.squaredNorm()};
}

// The least-squares second fundamental form of the vertex (g2_vertex_condition.hpp) as a
// bilinear form of tangent vectors in R^3.
class VertexForm {
 public:
  explicit VertexForm(const VertexJets& jets)
      : form_(second_fundamental_form(jets)),
        plane_(tangent_plane_basis(jets.normal, jets.tangents[0])) {}

  double operator()(const Vector3d& x, const Vector3d& y) const {
    const Vector2d a = plane_.transpose() * x, b = plane_.transpose() * y;
    return form_[0] * a.x() * b.x() + form_[1] * (a.x() * b.y() + a.y() * b.x()) +
           form_[2] * a.y() * b.y();
  }

 private:
  Vector3d form_;
  Eigen::Matrix<double, 3, 2> plane_;
};

ScalarEndJet with_value(double value) {
  ScalarEndJet jet = undetermined_scalar_jet();
  jet[0] = value;
  return jet;
}

ScalarEndJet squared(const ScalarEndJet& f) {
  return product(f, f);
}

// The k-th derivative of a I' + b T (L or R of Eq. 13) and of
// a^2 I'' + 2 a b T' + b^2 E + c I' + d T (F or G of Eq. 14).
Vector3d cross_derivative(const EdgeEnd& e, const ScalarEndJet& a, const ScalarEndJet& b, int k) {
  return product_derivative(a, e.spanning, 1, k) + product_derivative(b, e.normal_cross, 0, k);
}

Vector3d second_cross_derivative(const EdgeEnd& e, const ScalarEndJet& a, const ScalarEndJet& b,
                                 const ScalarEndJet& c, const ScalarEndJet& d, int k) {
  return product_derivative(squared(a), e.spanning, 2, k) +
         2.0 * product_derivative(product(a, b), e.normal_cross, 1, k) +
         product_derivative(squared(b), e.second_normal_cross, 0, k) +
         product_derivative(c, e.spanning, 1, k) + product_derivative(d, e.normal_cross, 0, k);
}

template <class Derivative>
VectorEndJet jet_of(const Derivative& derivative) {
  VectorEndJet jet;
  for (int k = 0; k <= kEndJetOrder; ++k) jet[k] = derivative(k);
  return jet;
}

using Decomposition = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>;

// The threshold must be set before compute(): the decomposition fixes the rank it eliminates
// with while computing, and a later setThreshold would leave the factors of another rank.
Decomposition decompose(const Eigen::MatrixXd& matrix) {
  Decomposition decomposition(matrix.rows(), matrix.cols());
  decomposition.setThreshold(kRankThreshold);
  decomposition.compute(matrix);
  return decomposition;
}

// The mean |V_i| of the vertex: the length its unknowns of other dimensions are measured in, so
// that the minimum-norm choices below do not depend on the unit of length.
double mean_tangent_length(const VertexJets& jets) {
  double sum = 0;
  for (const Vector3d& v : jets.tangents) sum += v.norm();
  return sum / jets.valence();
}

// Largest |A x - b| of a least-squares solution, and the rank of A.
template <class Rhs>
std::pair<Eigen::MatrixXd, int> solve_minimum_norm(const Eigen::MatrixXd& matrix, const Rhs& rhs,
                                                   double& residual) {
  const Decomposition decomposition = decompose(matrix);
  Eigen::MatrixXd solution = decomposition.solve(rhs);
  residual = (matrix * solution - rhs).cwiseAbs().maxCoeff();
  return {solution, static_cast<int>(decomposition.rank())};
}

// Rows of Sec. 6.5 at one corner with a', b', c', d' at zero: rho_A = R_i'' + F_j' and
// rho_B = G_i' + L_j''.
std::pair<Vector3d, Vector3d> partial_twist_residuals(const EdgeEnd& ei, const EdgeEnd& ej) {
  return {upper_cross_derivative(ei, 2) + lower_second_cross_derivative(ej, 1),
          upper_second_cross_derivative(ei, 1) + lower_cross_derivative(ej, 2)};
}

// The tangential parts of Sec. 6.5: a_j' I_j' + b_j' T_j = -rho_A and c_i' I_i' + d_i' T_i = -rho_B
// in the tangent plane, rho evaluated with a'..d' at zero (T'' and E' are normal and do not enter).
void set_partial_twist_tangential_parts(const std::vector<std::pair<Vector3d, Vector3d>>& rho,
                                        std::vector<EdgeEnd>& ends) {
  const int n = static_cast<int>(ends.size());
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const Vector2d ab = plane_coordinates(ends[j], -rho[i].first);
    const Vector2d cd = plane_coordinates(ends[i], -rho[i].second);
    ends[j].a[1] = ab.x();
    ends[j].b[1] = ab.y();
    ends[i].c[1] = cd.x();
    ends[i].d[1] = cd.y();
  }
}

// Row of Sec. 6.6 at one corner with E'' at zero: rho_K = G_i'' - F_j''.
Vector3d total_twist_residual(const EdgeEnd& ei, const EdgeEnd& ej) {
  return upper_second_cross_derivative(ei, 2) - lower_second_cross_derivative(ej, 2);
}

// The matrix of the normal parts of Sec. 6.6: s_i^2 on the diagonal, -q_{i+1}^2 beside it.
Eigen::MatrixXd total_twist_matrix(const std::vector<EdgeEnd>& ends) {
  const int n = static_cast<int>(ends.size());
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    matrix(i, i) += ends[i].s[0] * ends[i].s[0];
    matrix(i, j) -= ends[j].q[0] * ends[j].q[0];
  }
  return matrix;
}

// The normal parts of Sec. 6.5. With the unknowns at zero, rho_A = R_i'' + F_j' and
// rho_B = G_i' + L_j''; the unknowns enter as (expanded A_i, B_i: Appendix C, corrected in
// sec6_compatibility.py)
//   s_i T_i'' + 2 p_j q_j T_j'' + q_j^2 E_j' + a_j' I_j' + b_j' T_j = -rho_A,
//   2 r_i s_i T_i'' + s_i^2 E_i' + q_j T_j'' + c_i' I_i' + d_i' T_i = -rho_B,
// so the normal parts are 2n equations in t_i = T_i''.N, e_i = E_i'.N (columns i and n + i).
Eigen::MatrixXd partial_twist_matrix(const std::vector<EdgeEnd>& ends) {
  const int n = static_cast<int>(ends.size());
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const EdgeEnd &ei = ends[i], &ej = ends[j];
    matrix(2 * i, i) += ei.s[0];
    matrix(2 * i, j) += 2.0 * ej.p[0] * ej.q[0];
    matrix(2 * i, n + j) += ej.q[0] * ej.q[0];
    matrix(2 * i + 1, i) += 2.0 * ei.r[0] * ei.s[0];
    matrix(2 * i + 1, n + i) += ei.s[0] * ei.s[0];
    matrix(2 * i + 1, j) += ej.q[0];
  }
  return matrix;
}

// Right-hand side of the normal parts of Sec. 6.5 (rows 2i, 2i+1: -rho_A.N, -rho_B.N of sector
// i) and the residuals rho, both with T'', E' and a'..d' at zero.
using PartialTwistRhs = std::pair<Eigen::VectorXd, std::vector<std::pair<Vector3d, Vector3d>>>;

PartialTwistRhs partial_twist_rhs(std::vector<EdgeEnd> ends, const Vector3d& normal) {
  const int n = static_cast<int>(ends.size());
  for (EdgeEnd& e : ends) {
    e.normal_cross[2].setZero();
    e.second_normal_cross[1].setZero();
    e.a[1] = e.b[1] = e.c[1] = e.d[1] = 0.0;
  }
  Eigen::VectorXd rhs(2 * n);
  std::vector<std::pair<Vector3d, Vector3d>> rho(n);
  for (int i = 0; i < n; ++i) {
    rho[i] = partial_twist_residuals(ends[i], ends[(i + 1) % n]);
    rhs[2 * i] = -rho[i].first.dot(normal);
    rhs[2 * i + 1] = -rho[i].second.dot(normal);
  }
  return {rhs, rho};
}

// The normal parts of Sec. 6.5 with their unknowns measured in lengths, T''.N (dimensionless)
// times L and E'.N (1 / length) times L^2 (L = mean_tangent_length), so that the minimum-norm
// solution where the system is singular (valence 3, collinear opposite tangents, the regular
// valence-6 star) is the same for the mesh in any unit.
struct PartialTwistSystem {
  Eigen::MatrixXd matrix;       // partial_twist_matrix with its columns times scale
  Eigen::VectorXd scale;        // unknowns = scale * the solution in lengths
  Decomposition decomposition;  // of matrix
};

PartialTwistSystem partial_twist_system(const VertexJets& jets, const std::vector<EdgeEnd>& ends) {
  const int n = static_cast<int>(ends.size());
  const double length = mean_tangent_length(jets);
  Eigen::VectorXd scale(2 * n);
  scale << Eigen::VectorXd::Constant(n, 1.0 / length),
      Eigen::VectorXd::Constant(n, 1.0 / (length * length));
  Eigen::MatrixXd matrix = partial_twist_matrix(ends) * scale.asDiagonal();
  Decomposition decomposition = decompose(matrix);
  return {std::move(matrix), std::move(scale), std::move(decomposition)};
}

// Sec. 6.5 in place, given the partial twist system of the ends and their partial_twist_rhs:
// T'' and E' normal by the minimum-norm solution, then a'..d' from the tangential parts. Returns
// the largest residual.
double solve_partial_twists(const PartialTwistSystem& system, const Vector3d& normal,
                            const PartialTwistRhs& rhs_and_rho, std::vector<EdgeEnd>& ends) {
  const int n = static_cast<int>(ends.size());
  const auto& [rhs, rho] = rhs_and_rho;
  const Eigen::VectorXd in_lengths = system.decomposition.solve(rhs);
  const Eigen::VectorXd solution = system.scale.cwiseProduct(in_lengths);
  for (int i = 0; i < n; ++i) {
    ends[i].normal_cross[2] = solution[i] * normal;
    ends[i].second_normal_cross[1] = solution[n + i] * normal;
    ends[i].a[1] = ends[i].b[1] = ends[i].c[1] = ends[i].d[1] = 0.0;
  }
  set_partial_twist_tangential_parts(rho, ends);
  return (system.matrix * in_lengths - rhs).lpNorm<Eigen::Infinity>();
}

// Sec. 6.5 and 6.6 solvability (twist_solvability), given the partial twist system of the
// proposals.
TwistSolvability solvability(const PartialTwistSystem& system, const VertexJets& jets,
                             const std::vector<EdgeEnd>& proposals) {
  const int n = jets.valence();
  const Vector3d& normal = jets.normal;
  // Solvability conditions, affine in the normal parts x of the proposed I''', I'''' and T''' of
  // the incident edges (not in p''..s'' or a''..d''): y . rhs = 0 for every left null vector y
  // of the 6.5 matrix (singular at valence 3, at stars whose opposite tangents are collinear,
  // ...), and w . rho_K . N = 0 for the left null vector w of the 6.6 matrix (always singular),
  // after 6.5 is solved.
  const int partial_defect = static_cast<int>(system.matrix.rows() - system.decomposition.rank());
  // The left null space (that of the unscaled matrix too): the columns of Q (A P = Q R) beyond
  // the rank.
  const Eigen::MatrixXd partial_q = system.decomposition.householderQ();
  const Eigen::MatrixXd partial_null = partial_q.rightCols(partial_defect);
  const Eigen::JacobiSVD<Eigen::MatrixXd> total_svd(total_twist_matrix(proposals),
                                                    Eigen::ComputeFullU);
  const Eigen::VectorXd total_null = total_svd.matrixU().col(n - 1);
  // Term i of the 6.6 condition: the residual of the pair of ends (i, i + 1) with E'' = 0.
  const auto total_term = [&](int i, EdgeEnd ei, EdgeEnd ej) {
    ei.second_normal_cross[2].setZero();
    ej.second_normal_cross[2].setZero();
    return total_null[i] * total_twist_residual(ei, ej).dot(normal);
  };
  const auto total_condition = [&](const std::vector<EdgeEnd>& partial) {
    double value = 0.0;
    for (int i = 0; i < n; ++i) value += total_term(i, partial[i], partial[(i + 1) % n]);
    return value;
  };
  // The conditions at the proposals; `solved` has 6.5 solved.
  std::vector<EdgeEnd> solved = proposals;
  const PartialTwistRhs rhs = partial_twist_rhs(solved, normal);
  Eigen::VectorXd base(partial_defect + 1);
  base.head(partial_defect) = partial_null.transpose() * rhs.first;
  solve_partial_twists(system, normal, rhs, solved);
  base[partial_defect] = total_condition(solved);
  // Columns: I_i'''.N (through 6.5 and 6.6), then I_i''''.N and T_i'''.N (6.6 only), with
  // the coefficients of Eq. 13-14 (Leibniz rule, end_jet.hpp) and N.N = 1.
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(partial_defect + 1, 3 * n);
  const Eigen::VectorXd& w = total_null;
  // I_e''' enters rho_A and rho_B of sector e (R_e'' = r I''' + ..., G_e' = r^2 I''' + ...)
  // and of sector e - 1 (F_e' = p^2 I''' + ..., L_e'' = p I''' + ...) ...
  Eigen::MatrixXd rhs_changes = Eigen::MatrixXd::Zero(2 * n, n);
  for (int e = 0; e < n; ++e) {
    const int before = (e + n - 1) % n;
    const EdgeEnd& end = solved[e];
    rhs_changes(2 * e, e) -= end.r[0];
    rhs_changes(2 * e + 1, e) -= end.r[0] * end.r[0];
    rhs_changes(2 * before, e) -= end.p[0] * end.p[0];
    rhs_changes(2 * before + 1, e) -= end.p[0];
  }
  const Eigen::MatrixXd solution_changes =
      system.scale.asDiagonal() * system.decomposition.solve(rhs_changes);
  for (int e = 0; e < n; ++e) {
    const int before = (e + n - 1) % n;
    const EdgeEnd& end = solved[e];
    const auto solution_change = solution_changes.col(e);
    // ... and the 6.6 terms directly (G_e'' = 2 (r^2)' I''' + c I''' + ..., F_e'' likewise)
    // and through T'' (4 (r s)' + d, 4 (p q)' + b) and E' (2 (s^2)', 2 (q^2)') of every edge.
    double total = w[e] * (2.0 * squared(end.r)[1] + end.c[0]) -
                   w[before] * (2.0 * squared(end.p)[1] + end.a[0]);
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const EdgeEnd& ei = solved[i];
      const EdgeEnd& ej = solved[j];
      total += w[i] * ((4.0 * product(ei.r, ei.s)[1] + ei.d[0]) * solution_change[i] +
                       2.0 * squared(ei.s)[1] * solution_change[n + i]);
      total -= w[i] * ((4.0 * product(ej.p, ej.q)[1] + ej.b[0]) * solution_change[j] +
                       2.0 * squared(ej.q)[1] * solution_change[n + j]);
    }
    jacobian.col(e).head(partial_defect) = partial_null.transpose() * rhs_changes.col(e);
    jacobian(partial_defect, e) = total;
    // I_e'''' and T_e''' enter the 6.6 condition only through G_e'' (term e) and F_e''
    // (term e - 1), with the coefficients r_e^2, 2 r_e s_e and p_e^2, 2 p_e q_e.
    jacobian(partial_defect, n + e) = w[e] * end.r[0] * end.r[0] - w[before] * end.p[0] * end.p[0];
    jacobian(partial_defect, 2 * n + e) =
        w[e] * 2.0 * (end.r[0] * end.s[0]) - w[before] * 2.0 * (end.p[0] * end.q[0]);
  }
  return {base, jacobian};
}

}  // namespace

Vector3d lower_cross_derivative(const EdgeEnd& e, int k) {
  return cross_derivative(e, e.p, e.q, k);
}

Vector3d upper_cross_derivative(const EdgeEnd& e, int k) {
  return cross_derivative(e, e.r, e.s, k);
}

Vector3d lower_second_cross_derivative(const EdgeEnd& e, int k) {
  return second_cross_derivative(e, e.p, e.q, e.a, e.b, k);
}

Vector3d upper_second_cross_derivative(const EdgeEnd& e, int k) {
  return second_cross_derivative(e, e.r, e.s, e.c, e.d, k);
}

VectorEndJet lower_cross_derivative(const EdgeEnd& e) {
  return jet_of([&](int k) { return lower_cross_derivative(e, k); });
}

VectorEndJet upper_cross_derivative(const EdgeEnd& e) {
  return jet_of([&](int k) { return upper_cross_derivative(e, k); });
}

VectorEndJet lower_second_cross_derivative(const EdgeEnd& e) {
  return jet_of([&](int k) { return lower_second_cross_derivative(e, k); });
}

VectorEndJet upper_second_cross_derivative(const EdgeEnd& e) {
  return jet_of([&](int k) { return upper_second_cross_derivative(e, k); });
}

std::vector<EdgeEnd> first_order_end_conditions(const VertexJets& jets) {
  const int n = jets.valence();
  const Vector3d& normal = jets.normal;
  // Under the G2 vertex condition the normal parts of T'(1) and E(1) are those of the common
  // second fundamental form: T'.N = K(I', T), E.N = K(T, T). They equal the paper's
  // -(C^_ki + p C^_ii)/q = -(C^_ij + r C^_ii)/s (6.3, Appendix B) and the two expressions of 6.4.
  const VertexForm fundamental_form(jets);

  std::vector<EdgeEnd> ends(n);
  for (int i = 0; i < n; ++i) {
    const int k = (i + n - 1) % n, j = (i + 1) % n;
    EdgeEnd& e = ends[i];
    // 6.1, 6.2: I(1) = O, I'(1) = -V_i, I''(1) = C_ii, T(1) = [[N x V_i]].
    e.spanning[0] = jets.position;
    e.spanning[1] = -jets.tangents[i];
    e.spanning[2] = jets.second_derivatives[i];
    e.normal_cross[0] = normal.cross(jets.tangents[i]).normalized();
    // 6.2: L(1) = V_k, R(1) = V_j.
    const Vector2d pq = plane_coordinates(e, jets.tangents[k]);
    const Vector2d rs = plane_coordinates(e, jets.tangents[j]);
    e.p = with_value(pq.x());
    e.q = with_value(pq.y());
    e.r = with_value(rs.x());
    e.s = with_value(rs.y());
    // 6.3: L'(1) = -C_ki, R'(1) = -C_ij, with T'(1) normal.
    e.normal_cross[1] = fundamental_form(e.spanning[1], e.normal_cross[0]) * normal;
    const Vector2d dpq = plane_coordinates(e, -jets.twists[k] - e.p[0] * e.spanning[2]);
    const Vector2d drs = plane_coordinates(e, -jets.twists[i] - e.r[0] * e.spanning[2]);
    e.p[1] = dpq.x();
    e.q[1] = dpq.y();
    e.r[1] = drs.x();
    e.s[1] = drs.y();
    // 6.4: F(1) = C_kk, G(1) = C_jj, with E(1) normal.
    e.second_normal_cross[0] = fundamental_form(e.normal_cross[0], e.normal_cross[0]) * normal;
    const Vector2d ab =
        plane_coordinates(e, jets.second_derivatives[k] - e.p[0] * e.p[0] * e.spanning[2] -
                                 2.0 * e.p[0] * e.q[0] * e.normal_cross[1]);
    const Vector2d cd =
        plane_coordinates(e, jets.second_derivatives[j] - e.r[0] * e.r[0] * e.spanning[2] -
                                 2.0 * e.r[0] * e.s[0] * e.normal_cross[1]);
    e.a = with_value(ab.x());
    e.b = with_value(ab.y());
    e.c = with_value(cd.x());
    e.d = with_value(cd.y());
  }
  return ends;
}

void propose_spanning_third_derivatives(const VertexJets& jets, std::vector<EdgeEnd>& ends) {
  const Vector3d& normal = jets.normal;
  const VertexForm fundamental_form(jets);
  for (EdgeEnd& e : ends) {
    const Vector3d& first = e.spanning[1];
    const Vector3d& second = e.spanning[2];
    const double curvature = second.dot(normal) / first.squaredNorm();
    const double normal_part =
        fundamental_form(second, first) + 2.0 * curvature * first.dot(second);
    e.spanning[3] += (normal_part - e.spanning[3].dot(normal)) * normal;
  }
}

CompatibilitySolution partial_twist_compatibility(const VertexJets& jets,
                                                  std::vector<EdgeEnd> ends) {
  const PartialTwistSystem system = partial_twist_system(jets, ends);
  CompatibilitySolution result;
  result.residual =
      solve_partial_twists(system, jets.normal, partial_twist_rhs(ends, jets.normal), ends);
  result.rank = static_cast<int>(system.decomposition.rank());
  result.unknowns = static_cast<int>(system.matrix.cols());
  result.ends = std::move(ends);
  return result;
}

CompatibilitySolution total_twist_compatibility(const VertexJets& jets, std::vector<EdgeEnd> ends) {
  const int n = jets.valence();
  const Vector3d& normal = jets.normal;
  for (EdgeEnd& e : ends) e.second_normal_cross[2].setZero();
  // Sec. 6.6 (expanded K_i is Appendix D, corrected in sec6_compatibility.py):
  //   s_i^2 E_i'' - q_j^2 E_j'' + c_i'' I_i' + d_i'' T_i - a_j'' I_j' - b_j'' T_j = K_i.
  // E'' is taken normal. Tangential parts: the least change of the proposed a''..d'' per corner,
  // c'' and a'' (dimensionless) measured in lengths as c'' L and a'' L (L = mean_tangent_length),
  // like d'' and b''.
  // Normal parts: rank n-1 (prod s_i^2 = prod q_i^2), solved in the minimum-norm sense.
  const Eigen::MatrixXd matrix = total_twist_matrix(ends);
  const Eigen::Matrix<double, 3, 2> plane = tangent_plane_basis(normal, jets.tangents[0]);
  const double length = mean_tangent_length(jets);
  const Eigen::Vector4d scale(1.0 / length, 1.0, 1.0 / length, 1.0);
  CompatibilitySolution result;
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const Vector3d rho = total_twist_residual(ends[i], ends[j]);
    rhs[i] = -rho.dot(normal);
    Eigen::Matrix<double, 2, 4> coefficients;
    coefficients << plane.transpose() * ends[i].spanning[1],
        plane.transpose() * ends[i].normal_cross[0], -plane.transpose() * ends[j].spanning[1],
        -plane.transpose() * ends[j].normal_cross[0];
    const Vector2d target = -plane.transpose() * rho;
    coefficients = coefficients * scale.asDiagonal();
    const Eigen::Vector4d change = scale.cwiseProduct(
        coefficients.transpose() * (coefficients * coefficients.transpose()).ldlt().solve(target));
    ends[i].c[2] += change[0];
    ends[i].d[2] += change[1];
    ends[j].a[2] += change[2];
    ends[j].b[2] += change[3];
    result.correction = std::max(result.correction, change.lpNorm<Eigen::Infinity>());
  }
  double normal_residual = 0.0;
  const auto [solution, rank] = solve_minimum_norm(matrix, rhs, normal_residual);
  result.rank = rank;
  result.unknowns = n;
  for (int i = 0; i < n; ++i) ends[i].second_normal_cross[2] = solution(i, 0) * normal;
  for (int i = 0; i < n; ++i) {
    result.residual =
        std::max(result.residual, total_twist_residual(ends[i], ends[(i + 1) % n]).norm());
  }
  result.ends = std::move(ends);
  return result;
}

TwistSolvability twist_solvability(const VertexJets& jets, const std::vector<EdgeEnd>& ends) {
  return solvability(partial_twist_system(jets, ends), jets, ends);
}

CompatibilitySolution twist_compatibility(const VertexJets& jets, std::vector<EdgeEnd> ends) {
  const int n = jets.valence();
  const Vector3d& normal = jets.normal;
  const PartialTwistSystem system = partial_twist_system(jets, ends);
  // The least change of the normal parts of the proposals (minimum norm, T''' measured in lengths
  // as T''' L like I''' and I'''') that meets the solvability conditions is applied.
  const auto [base, jacobian] = solvability(system, jets, ends);
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(3 * n);
  scale.tail(n).setConstant(1.0 / mean_tangent_length(jets));
  const auto proposal = [n](std::vector<EdgeEnd>& e, int k) -> Vector3d& {
    if (k < n) return e[k].spanning[3];
    if (k < 2 * n) return e[k - n].spanning[4];
    return e[k - 2 * n].normal_cross[3];
  };
  // Minimum-norm step over the directions the conditions really depend on: with the proposals
  // in lengths the Jacobian is dimensionless (length of condition per length of proposal), so
  // its singular values are cut absolutely; rounding-level dependence must not produce a step.
  const Eigen::JacobiSVD<Eigen::MatrixXd> jacobian_svd(jacobian * scale.asDiagonal(),
                                                       Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::VectorXd step = Eigen::VectorXd::Zero(3 * n);
  for (int k = 0; k < jacobian_svd.singularValues().size(); ++k) {
    const double sigma = jacobian_svd.singularValues()[k];
    if (!(sigma > kDependenceThreshold)) break;
    step -= jacobian_svd.matrixU().col(k).dot(base) / sigma * jacobian_svd.matrixV().col(k);
  }
  step = scale.cwiseProduct(step);
  for (int k = 0; k < 3 * n; ++k) proposal(ends, k) += step[k] * normal;
  // The 6.5 matrix depends only on p..s, which the step leaves as they are.
  const double partial_residual =
      solve_partial_twists(system, normal, partial_twist_rhs(ends, normal), ends);
  CompatibilitySolution result = total_twist_compatibility(jets, std::move(ends));
  result.residual = std::max(result.residual, partial_residual);
  result.correction = std::max(result.correction, step.lpNorm<Eigen::Infinity>());
  return result;
}

double corner_mismatch(const std::vector<EdgeEnd>& ends, int sector, int order) {
  const int n = static_cast<int>(ends.size());
  const EdgeEnd& ei = ends[sector];
  const EdgeEnd& ej = ends[(sector + 1) % n];
  const VectorEndJet lower_j = lower_cross_derivative(ej);
  const VectorEndJet upper_i = upper_cross_derivative(ei);
  const VectorEndJet lower_second_j = lower_second_cross_derivative(ej);
  const VectorEndJet upper_second_i = upper_second_cross_derivative(ei);
  // Pairs (edge i's value, edge j's value) of each mixed partial of S_i, by derivative order.
  const std::vector<std::pair<Vector3d, Vector3d>> by_order[5] = {
      {{ei.spanning[0], ej.spanning[0]}},
      {{-ei.spanning[1], lower_j[0]}, {upper_i[0], -ej.spanning[1]}},
      {{ei.spanning[2], lower_second_j[0]},
       {upper_second_i[0], ej.spanning[2]},
       {upper_i[1], lower_j[1]}},
      {{upper_i[2], -lower_second_j[1]}, {-upper_second_i[1], lower_j[2]}},
      {{upper_second_i[2], lower_second_j[2]}},
  };
  double mismatch = 0.0;
  for (int k = 0; k <= std::min(order, 4); ++k) {
    for (const auto& [from_i, from_j] : by_order[k]) {
      const double difference = (from_i - from_j).norm();
      if (std::isnan(difference)) return difference;
      mismatch = std::max(mismatch, difference);
    }
  }
  return mismatch;
}

}  // namespace meshspline::coons
