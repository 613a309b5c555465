// Plane sections (analysis layer) of Clough-Tocher results against curves known in closed form: a
// quadratic height field (which the Clough-Tocher interpolant reproduces exactly) cut by X = c, and
// a torus cut by Z = c.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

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

// A flat plate at x = 5000 cut by Y planes: the profile panel has no width in X. Its ticks
// once accumulated t += step with a step that rounding could not add to 5000 (a hang).
TEST(PlaneSections, SvgOfAPanelWithoutWidthFarFromTheOriginEnds) {
  std::vector<PlaneSection> sections;
  for (const double y : {0.25, 0.5}) {
    PlaneSection s;
    s.axis = 1;
    s.value = y;
    s.polylines = {{{5000, y, 0}, {5000, y, 1}}};
    sections.push_back(s);
  }
  std::ostringstream svg;
  write_sections_svg(svg, sections);
  const std::string text = svg.str();
  EXPECT_NE(text.find("Profile"), std::string::npos);
  EXPECT_NE(text.find(">5000<"), std::string::npos);
  EXPECT_LT(std::count(text.begin(), text.end(), '\n'), 200);
}

TEST(PlaneSections, PlaneAlongTriangulationEdgesIsOneCurve) {
  // Sites on an 11 x 11 grid of step 0.1: the planes x = 0.1 k run along triangle edges, met
  // by the patches up to rounding, and the values a + k step that `sections --x a:b:step`
  // makes are off the edges by a rounding step (0.1 + 2 * 0.1 = 0.30000000000000004). Each
  // must give one curve across the whole square, on the quadratic the interpolant reproduces.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j)
      points.emplace_back(i / 10.0, j / 10.0, quadratic(i / 10.0, j / 10.0));
  const auto built = build_height_field(points, TriangulationMethod::kDelaunay);
  const PatchSet set = height_field_patches(built.interpolant, built.method);
  for (int k = 0; k <= 8; ++k) {
    const double x = 0.1 + k * 0.1;
    const PlaneSection s = plane_section(set, 0, x, 1e-5);
    ASSERT_EQ(s.polylines.size(), 1u) << "x = " << x;
    const auto& line = s.polylines[0];
    EXPECT_NEAR(std::min(line.front().y(), line.back().y()), 0.0, 1e-12) << "x = " << x;
    EXPECT_NEAR(std::max(line.front().y(), line.back().y()), 1.0, 1e-12) << "x = " << x;
    for (const auto& p : line) EXPECT_NEAR(p.z(), quadratic(x, p.y()), 1e-11) << "x = " << x;
  }
}

// The drawn points of the polyline whose title is `title`.
std::vector<Eigen::Vector2d> drawn_points(const std::string& svg, const std::string& title) {
  const std::size_t end = svg.find("<title>" + title + "</title>");
  const std::size_t start = svg.rfind("points=\"", end) + 8;
  std::istringstream in(svg.substr(start, svg.find('"', start) - start));
  std::vector<Eigen::Vector2d> points;
  for (double x, y; in >> x && in.ignore(1) && in >> y;) points.emplace_back(x, y);
  return points;
}

TEST(PlaneSections, BodyPlanDrawsAftStationsLeftOfTheCentrelineAtOneScale) {
  // Stations X = 1 and X = 3, the middle station X = 2: X = 1 is aft, drawn mirrored.
  const std::vector<PlaneSection> sections = {
      {0, 1.0, {{Eigen::Vector3d(1, 0.5, 0), Eigen::Vector3d(1, 0.8, 1)}}},
      {0, 3.0, {{Eigen::Vector3d(3, 0.25, 0), Eigen::Vector3d(3, 0.4, 0.5)}}}};
  std::ostringstream out;
  write_sections_svg(out, sections);
  const std::string svg = out.str();
  const std::size_t cl = svg.find("stroke-dasharray");
  ASSERT_NE(cl, std::string::npos);
  const std::size_t x1 = svg.find("x1=\"", cl) + 4;
  const double centreline = std::stod(svg.substr(x1, svg.find('"', x1) - x1));
  const auto aft = drawn_points(svg, "X = 1"), fore = drawn_points(svg, "X = 3");
  ASSERT_EQ(aft.size(), 2u);
  ASSERT_EQ(fore.size(), 2u);
  for (const auto& p : aft) EXPECT_LT(p.x(), centreline);
  for (const auto& p : fore) EXPECT_GT(p.x(), centreline);
  // Half-breadth 0.5 aft and 0.25 forward at Z = 0: distances from the centreline 2 : 1.
  EXPECT_NEAR((centreline - aft[0].x()) / (fore[0].x() - centreline), 2.0, 1e-4);
  // Same scale on both axes: the drawn slope is dy / dz = 0.3 (and 0.3 forward).
  const Eigen::Vector2d d = aft[1] - aft[0], e = fore[1] - fore[0];
  EXPECT_NEAR(d.x() / d.y(), 0.3, 1e-4);  // mirrored: y grows to the left, up is -y in SVG
  EXPECT_NEAR(e.x() / e.y(), -0.3, 1e-4);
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
