// The vertex second fundamental form (second_fundamental_form.hpp) against closed forms, and
// the curvature conditions of the curve net at odd-valence vertices (curve_net.hpp) measured
// on the net it builds.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numbers>
#include <vector>

#include "biquartic/curve_net.hpp"
#include "biquartic/second_fundamental_form.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::biquartic {
namespace {

// A fan of triangles around vertex 0 at point(0, 0), its k neighbours at point(h, angle),
// with normal(q) at every vertex.
struct Fan {
  PolyMesh mesh;
  std::vector<Eigen::Vector3d> normals;
};

Fan fan(int k, double h, const std::function<Eigen::Vector3d(double, double)>& point,
        const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& normal) {
  PolygonSoup soup;
  soup.positions.push_back(point(0, 0));
  for (int i = 0; i < k; ++i)  // uneven angles: no symmetry to hide errors
    soup.positions.push_back(point(h, 2 * std::numbers::pi * (i + 0.3 * std::sin(i)) / k));
  for (int i = 0; i < k; ++i)
    soup.faces.push_back({VertexId(0), VertexId(1 + i), VertexId(1 + (i + 1) % k)});
  std::vector<Eigen::Vector3d> normals;
  for (const Eigen::Vector3d& p : soup.positions) normals.push_back(normal(p).normalized());
  return {PolyMesh(soup), normals};
}

TEST(SecondFundamentalForm, ExactOnASphere) {
  const double radius = 1.7;
  const Fan f = fan(
      5, 0.6,
      [&](double polar, double azimuth) {
        return Eigen::Vector3d(radius * std::sin(polar) * std::cos(azimuth),
                               radius * std::sin(polar) * std::sin(azimuth),
                               radius * std::cos(polar));
      },
      [](const Eigen::Vector3d& p) { return p; });
  const SecondFundamentalForm form = fit_second_fundamental_form(f.mesh, f.normals, VertexId(0));
  for (const Eigen::Vector3d& a : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.6, -0.8, 0)}) {
    EXPECT_NEAR(form(a, a), -1 / radius, 1e-12);
    EXPECT_NEAR(form(a, Eigen::Vector3d(0, 0, 1).cross(a)), 0, 1e-12);
  }
}

// Every neighbour on the normal line (zero planar offset): nothing to fit, the zero form.
TEST(SecondFundamentalForm, ZeroWithoutPlanarOffsets) {
  const Fan f = fan(
      4, 0.5, [](double h, double angle) { return Eigen::Vector3d(0, 0, h * (1 + angle)); },
      [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 0, 1); });
  const SecondFundamentalForm form = fit_second_fundamental_form(f.mesh, f.normals, VertexId(0));
  EXPECT_EQ(form.coefficients, Eigen::Vector3d::Zero());
  EXPECT_NEAR(form.e1.cross(form.e2).dot(Eigen::Vector3d(0, 0, 1)), 1, 1e-15);
}

// z = (a x^2 + 2 b x y + c y^2) / 2 with its exact normals: II at the origin is (a, b, c);
// the fit's error falls with the square of the ring size.
TEST(SecondFundamentalForm, ConvergesOnAParaboloid) {
  const double a = 0.8, b = -0.5, c = 1.9;
  const auto point = [&](double h, double angle) {
    const double x = h * std::cos(angle), y = h * std::sin(angle);
    return Eigen::Vector3d(x, y, (a * x * x + 2 * b * x * y + c * y * y) / 2);
  };
  const auto normal = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(-(a * p.x() + b * p.y()), -(b * p.x() + c * p.y()), 1);
  };
  double previous = 0;
  for (double h : {0.2, 0.1, 0.05}) {
    const Fan f = fan(6, h, point, normal);
    const SecondFundamentalForm form = fit_second_fundamental_form(f.mesh, f.normals, VertexId(0));
    const Eigen::Vector3d x(1, 0, 0), y(0, 1, 0);
    const double error =
        std::max({std::abs(form(x, x) - a), std::abs(form(x, y) - b), std::abs(form(y, y) - c)});
    std::cout << "paraboloid, ring size " << h << ": largest error of II " << error << '\n';
    if (previous > 0) {
      EXPECT_LT(error, previous / 3.5) << "ring size " << h;  // second order
    }
    previous = error;
  }
  EXPECT_LT(previous, 0.05);
}

// The quad mesh of a corpus mesh with triangles or n-gons and its curve net.
struct QuadNet {
  coons::QuadMesh quads;
  std::vector<Eigen::Vector3d> normals;
  CurveNet net;
};

QuadNet quad_net(const char* name) {
  const PolyMesh mesh(
      read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name));
  QuadNet q{coons::quadrangulate(mesh), {}, {}};
  for (const auto& n : q.quads.normals) q.normals.push_back(*n);
  q.net = build_curve_net(q.quads.mesh, q.normals);
  return q;
}

// At every interior odd-valence vertex: the normal curvatures n . X_i''(0) / |X_i'(0)|^2 of
// the leaving curves come from one form (least squares over the k >= 3 directions, residual
// only rounding where k = 5), and the final edge normals' cross slopes are -II(t_i, m_i) of
// that form, the only solution of the corner conditions. Returns the largest deviation of
// each, relative to the largest curvature.
std::pair<double, double> odd_vertex_residuals(const QuadNet& q) {
  const PolyMesh& mesh = q.quads.mesh;
  double curvature = 0, slope = 0;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    const VertexId id(v);
    if (mesh.is_boundary(id) || mesh.valence(id) % 2 == 0) continue;
    const Eigen::Vector3d& n = q.normals[v];
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::vector<EdgeNet> edges;
    for (const HalfedgeId h : mesh.outgoing(id)) edges.push_back(oriented(q.net, mesh, h));
    const Eigen::Index k = static_cast<Eigen::Index>(edges.size());
    Eigen::MatrixXd rows(k, 3);
    Eigen::VectorXd kappa(k);
    for (Eigen::Index i = 0; i < k; ++i) {
      const Eigen::Vector3d t = edges[i].curve.derivative(0, 1);
      const double x = t.dot(e1) / t.norm(), y = t.dot(e2) / t.norm();
      rows.row(i) << x * x, 2 * x * y, y * y;
      kappa(i) = n.dot(edges[i].curve.derivative(0, 2)) / t.squaredNorm();
    }
    const Eigen::Vector3d lmn = rows.colPivHouseholderQr().solve(kappa);
    const double scale = kappa.cwiseAbs().maxCoeff() + 1e-300;
    curvature = std::max(curvature, (rows * lmn - kappa).cwiseAbs().maxCoeff() / scale);
    for (Eigen::Index i = 0; i < k; ++i) {
      const Eigen::Vector3d t = edges[i].curve.derivative(0, 1);
      const Eigen::Vector3d m = n.cross(t.normalized());
      const double tx = t.dot(e1), ty = t.dot(e2), mx = m.dot(e1), my = m.dot(e2);
      const double form = lmn(0) * tx * mx + lmn(1) * (tx * my + ty * mx) + lmn(2) * ty * my;
      const double g = edges[i].normal.derivative(0, 1).dot(m);
      slope = std::max(slope, std::abs(g + form) / (scale * t.norm()));
    }
  }
  return {curvature, slope};
}

// Triangle centres (valence 3): before the curvature conditions the corner conditions asked
// these curves for cross slopes that turned 20 edge normals over (and folded 40 patches).
TEST(CurveNetCurvatureConditions, HoldAtTheTriangleCentresOfAQuadrangulatedTorus) {
  const QuadNet q = quad_net("generated/torus_10x8_tri.obj");
  EXPECT_TRUE(q.net.curvature_conditions);
  EXPECT_EQ(q.net.collinear_vertices, 0);
  const double slope = odd_vertex_residuals(q).second;
  std::cout << "torus_10x8_tri: cross slopes at valence 3 off -II(t, m) by " << slope << '\n';
  EXPECT_LE(slope, 1e-10);
  EXPECT_TRUE(q.net.overturned.empty()) << q.net.overturned.size() << " edge normals turn over";
}

// Pentagon centres (valence 5): five curvatures from one form is a real condition.
TEST(CurveNetCurvatureConditions, HoldAtThePentagonCentresOfAQuadrangulatedDodecahedron) {
  const QuadNet q = quad_net("real/dodecahedron_poly.obj");
  EXPECT_TRUE(q.net.curvature_conditions);
  const auto [curvature, slope] = odd_vertex_residuals(q);
  std::cout << "dodecahedron_poly: curvatures at valence 5 off one form by " << curvature
            << ", cross slopes off -II(t, m) by " << slope << '\n';
  EXPECT_LE(curvature, 1e-12);
  EXPECT_LE(slope, 1e-10);
}

}  // namespace
}  // namespace meshspline::biquartic
