// Plane sections (analysis layer) of Clough-Tocher results against curves known in closed form: a
// quadratic height field (which the Clough-Tocher interpolant reproduces exactly) cut by X = c, and
// a torus cut by Z = c.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "meshspline/clough_tocher_build.hpp"
#include "meshspline/clough_tocher_patches.hpp"
#include "meshspline/plane_sections.hpp"

namespace meshspline::clough_tocher {
using analysis::plane_section;
using analysis::PlaneSection;
using analysis::write_sections_csv;
using analysis::write_sections_svg;
namespace {

double quadratic(double x, double y) {
  return 0.3 + x - 2 * y + 1.5 * x * x - x * y + 0.7 * y * y;
}

TEST(PlaneSections, StationOfAQuadraticHeightField) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int i = 0; i < 60; ++i) points.emplace_back(u(rng), u(rng), 0.0);
  for (auto& p : points) p.z() = quadratic(p.x(), p.y());
  const auto built = build_height_field(points, TriangulationMethod::kDelaunay);
  const PatchSet set = height_field_patches(built.interpolant, built.method);
  const double tolerance = 1e-4;
  const PlaneSection s = plane_section(set, 0, 0.37, tolerance);
  ASSERT_EQ(s.polylines.size(), 1u);  // the unit square meets x = 0.37 in one segment
  const auto& line = s.polylines[0];
  EXPECT_NEAR(std::min(line.front().y(), line.back().y()), 0.0, 1e-12);
  EXPECT_NEAR(std::max(line.front().y(), line.back().y()), 1.0, 1e-12);
  double worst_plane = 0.0, worst_curve = 0.0, worst_chord = 0.0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    worst_plane = std::max(worst_plane, std::abs(line[i].x() - 0.37));
    worst_curve = std::max(worst_curve, std::abs(line[i].z() - quadratic(0.37, line[i].y())));
    if (i == 0) continue;
    const Eigen::Vector3d mid = 0.5 * (line[i] + line[i - 1]);
    worst_chord = std::max(worst_chord, std::abs(mid.z() - quadratic(0.37, mid.y())));
  }
  EXPECT_LT(worst_plane, 1e-12);
  EXPECT_LT(worst_curve, 1e-11);
  EXPECT_LT(worst_chord, tolerance);
  std::ostringstream csv, svg;
  write_sections_csv(csv, {s});
  write_sections_svg(svg, {s});
  const std::string text = csv.str();
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')), line.size() + 1);
  EXPECT_NE(svg.str().find("Body plan"), std::string::npos);
  EXPECT_EQ(svg.str().find("Waterlines"), std::string::npos);
}

TEST(PlaneSections, WaterlineOfATorusIsTwoClosedLoops) {
  std::vector<Eigen::Vector3d> points;
  std::vector<Triangle> triangles;
  const int m = 24, n = 16;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      const double a = 2 * M_PI * i / m, b = 2 * M_PI * j / n;
      points.emplace_back((2 + std::cos(b)) * std::cos(a), (2 + std::cos(b)) * std::sin(a),
                          std::sin(b));
    }
  auto id = [&](int i, int j) { return ((i + m) % m) * n + (j + n) % n; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const auto built = build_surface(points, TriangulationMethod::kDelaunay, triangles);
  const PatchSet set = surface_patches(built.interpolant, built.method);
  const PlaneSection s = plane_section(set, 2, 0.5, 1e-4);
  ASSERT_EQ(s.polylines.size(), 2u);
  // The torus meets z = 0.5 in circles of radius 2 -+ sqrt(0.75); the interpolant is close.
  std::vector<double> radii;
  for (const auto& line : s.polylines) {
    EXPECT_LT((line.front() - line.back()).norm(), 1e-9);  // closed
    double mean = 0.0;
    for (const auto& p : line) {
      EXPECT_NEAR(p.z(), 0.5, 1e-12);
      mean += p.head<2>().norm() / static_cast<double>(line.size());
    }
    radii.push_back(mean);
  }
  std::sort(radii.begin(), radii.end());
  EXPECT_NEAR(radii[0], 2 - std::sqrt(0.75), 0.02);
  EXPECT_NEAR(radii[1], 2 + std::sqrt(0.75), 0.02);
}

}  // namespace
}  // namespace meshspline::clough_tocher
