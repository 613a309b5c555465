// Height fields z = f(x, y) built from scattered points: C1 measured across every edge,
// quadratic precision of the whole pipeline, accuracy on Franke's function, the
// data-dependent triangulation, and the exact bicubic patches.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "clough_tocher/cubic_triangle.hpp"
#include "meshspline/clough_tocher_build.hpp"
#include "meshspline/clough_tocher_gradients.hpp"
#include "meshspline/clough_tocher_patches.hpp"
#include "meshspline/clough_tocher_triangulation.hpp"
#include "meshspline/error.hpp"
#include "meshspline/scattered_points.hpp"

namespace meshspline::clough_tocher {
namespace {

// Franke's test function F1 (Renka & Brown, ACM TOMS 792).
double franke(double x, double y) {
  return 0.75 * std::exp(-(std::pow(9 * x - 2, 2) + std::pow(9 * y - 2, 2)) / 4) +
         0.75 * std::exp(-std::pow(9 * x + 1, 2) / 49 - (9 * y + 1) / 10) +
         0.5 * std::exp(-(std::pow(9 * x - 7, 2) + std::pow(9 * y - 3, 2)) / 4) -
         0.2 * std::exp(-std::pow(9 * x - 4, 2) - std::pow(9 * y - 7, 2));
}

std::vector<Eigen::Vector3d> franke_data(const std::string& file) {
  std::vector<Eigen::Vector3d> points =
      read_scattered_points(std::string(MESHSPLINE_TEST_DATA) + "/corpus/scattered/" + file, 2)
          .points;
  for (auto& p : points) p.z() = franke(p.x(), p.y());
  return points;
}

std::vector<Eigen::Vector3d> random_data(int n, unsigned seed, double (*f)(double, double)) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng);
    points.emplace_back(x, y, f(x, y));
  }
  return points;
}

// Max |s - f| over a 201 x 201 grid of [margin, 1 - margin]^2, at the points inside the
// triangulation.
double max_error(const ScalarInterpolant& s, double (*f)(double, double), double margin = 0.0) {
  const HeightFieldLocator locator(s);
  double worst = 0.0;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 200; ++j) {
      const Eigen::Vector2d x(margin + (1 - 2 * margin) * i / 200.0,
                              margin + (1 - 2 * margin) * j / 200.0);
      if (const auto l = locator.locate(x))
        worst = std::max(worst, std::abs(s.value(l->triangle, l->barycentric) - f(x.x(), x.y())));
    }
  return worst;
}

// Largest gradient jump across any interior edge, 33 points per edge, each side's gradient
// from its own piece, relative to the size of the terms the gradient sums (the largest
// coefficient times the largest barycentric gradient of the two pieces): on the hull's
// slivers those terms reach 1e4 while the data are O(1).
double max_gradient_jump(const ScalarInterpolant& s) {
  std::map<std::pair<int, int>, std::pair<std::size_t, int>>
      half;  // directed edge -> (triangle, k)
  for (std::size_t t = 0; t < s.triangles().size(); ++t)
    for (int k = 0; k < 3; ++k) half[{s.triangles()[t][k], s.triangles()[t][(k + 1) % 3]}] = {t, k};
  auto gradient = [&](std::size_t t, int k, double u) {
    const CubicJet<double> jet =
        evaluate_cubic(piece_net(s.net(t), k), Eigen::Vector3d(0, 1 - u, u));
    const auto g = barycentric_gradients(sub_triangle(s.corners(t), k));
    return Eigen::Vector3d(jet.d[0] * g[0] + jet.d[1] * g[1] + jet.d[2] * g[2]);
  };
  auto term_size = [&](std::size_t t, int k) {
    double c = 0.0, g = 0.0;
    for (double b : piece_net(s.net(t), k)) c = std::max(c, std::abs(b));
    for (const auto& v : barycentric_gradients(sub_triangle(s.corners(t), k)))
      g = std::max(g, v.norm());
    return c * g;
  };
  double worst = 0.0;
  int edges = 0;
  for (const auto& [e, side] : half) {
    const auto twin = half.find({e.second, e.first});
    if (twin == half.end() || e.first > e.second) continue;
    ++edges;
    const double scale = std::max(term_size(side.first, side.second),
                                  term_size(twin->second.first, twin->second.second));
    for (int i = 0; i < 33; ++i) {
      const double u = i / 32.0;
      const Eigen::Vector3d a = gradient(side.first, side.second, u);
      const Eigen::Vector3d b = gradient(twin->second.first, twin->second.second, 1 - u);
      worst = std::max(worst, (a - b).norm() / scale);
    }
  }
  EXPECT_GT(edges, 0);
  return worst;
}

TEST(HeightField, IsC1AcrossEveryEdgeOfTheDelaunayAndTheDataDependentTriangulation) {
  for (const auto method : {TriangulationMethod::kDelaunay, TriangulationMethod::kDataDependent}) {
    const auto built = build_height_field(franke_data("franke100.xy"), method);
    const double jump = max_gradient_jump(built.interpolant);
    RecordProperty(method == TriangulationMethod::kDelaunay ? "jump_delaunay" : "jump_ddt",
                   std::to_string(jump));
    std::printf("relative gradient jump %.3g\n", jump);
    EXPECT_LT(jump, 1e-13);
  }
}

double quadratic(double x, double y) {
  return 0.3 + x - 2 * y + 1.5 * x * x - x * y + 0.7 * y * y;
}

TEST(HeightField, ReproducesQuadraticsFromPointsAlone) {
  // Exact gradient estimation for quadratics + quadratic precision of the split.
  const auto built =
      build_height_field(random_data(60, 5, quadratic), TriangulationMethod::kDelaunay);
  EXPECT_LT(max_error(built.interpolant, quadratic), 1e-12);
}

TEST(HeightField, FrankeAccuracy) {
  // The estimator was not tuned on any point set (k = 12 and the weights are fixed a priori).
  // Measured max errors: franke100 0.0477, lawson25 0.124, random 100 points 0.117 (its hull
  // leaves slivers along [0, 1]^2's sides; inside [0.1, 0.9]^2 0.0463), random 1600 points 0.00198.
  // The bound is for franke100, the classic node set of TOMS 792.
  const double franke100 = max_error(
      build_height_field(franke_data("franke100.xy"), TriangulationMethod::kDelaunay).interpolant,
      franke);
  const double lawson25 = max_error(
      build_height_field(franke_data("lawson25.xy"), TriangulationMethod::kDelaunay).interpolant,
      franke);
  const auto random =
      build_height_field(random_data(100, 1, franke), TriangulationMethod::kDelaunay);
  const double random100 = max_error(random.interpolant, franke);
  const double random100_inside = max_error(random.interpolant, franke, 0.1);
  RecordProperty("franke100", std::to_string(franke100));
  RecordProperty("lawson25", std::to_string(lawson25));
  RecordProperty("random100", std::to_string(random100));
  std::printf("max error vs F1: franke100 %.4g, lawson25 %.4g, random100 %.4g (%.4g inside)\n",
              franke100, lawson25, random100, random100_inside);
  EXPECT_LT(franke100, 0.06);
  EXPECT_LT(random100_inside, 0.06);
  // Convergence: 16 times the points, clearly smaller error.
  const double random1600 = max_error(
      build_height_field(random_data(1600, 1, franke), TriangulationMethod::kDelaunay).interpolant,
      franke);
  std::printf("random1600 %.4g\n", random1600);
  EXPECT_LT(random1600, random100 / 8);
}

TEST(HeightField, DataDependentSwapsLowerTheEnergyAndTerminate) {
  const auto delaunay =
      build_height_field(franke_data("franke100.xy"), TriangulationMethod::kDelaunay);
  const auto ddt =
      build_height_field(franke_data("franke100.xy"), TriangulationMethod::kDataDependent);
  ASSERT_TRUE(ddt.swaps.has_value());
  EXPECT_TRUE(ddt.swaps->converged);
  EXPECT_GT(ddt.swaps->swaps, 0);
  EXPECT_DOUBLE_EQ(ddt.initial_energy, delaunay.interpolant.energy());
  EXPECT_NEAR(ddt.swaps->final_energy, ddt.interpolant.energy(), 1e-9 * ddt.interpolant.energy());
  EXPECT_LT(ddt.interpolant.energy(), delaunay.interpolant.energy());
  std::printf("energy Delaunay %.6g, data-dependent %.6g (%d swaps, %d passes)\n",
              delaunay.interpolant.energy(), ddt.interpolant.energy(), ddt.swaps->swaps,
              ddt.swaps->passes);
  // Same triangle count (Euler), every triangle counter-clockwise: still a triangulation.
  EXPECT_EQ(ddt.interpolant.triangles().size(), delaunay.interpolant.triangles().size());
  for (std::size_t t = 0; t < ddt.interpolant.triangles().size(); ++t) {
    const auto c = ddt.interpolant.corners(t);
    EXPECT_GT((c[1] - c[0]).cross(c[2] - c[0]).z(), 0.0);
  }
  // Local optimum: no single remaining swap lowers the energy (checked by a second run).
  std::vector<Triangle> triangles = ddt.interpolant.triangles();
  const auto again = build_height_field(franke_data("franke100.xy"),
                                        TriangulationMethod::kDataDependent, triangles);
  EXPECT_EQ(again.swaps->swaps, 0);
}

TEST(HeightField, PatchesAreTheCubicPiecesExactly) {
  const auto built = build_height_field(franke_data("lawson25.xy"), TriangulationMethod::kDelaunay);
  const ScalarInterpolant& s = built.interpolant;
  const PatchSet set = height_field_patches(s, built.method);
  ASSERT_EQ(set.patches.size(), 3 * s.triangles().size());
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (std::size_t p = 0; p < set.patches.size(); ++p) {
    const std::size_t t = p / 3;
    const int k = static_cast<int>(p % 3);
    const auto piece = sub_triangle(s.corners(t), k);
    for (int i = 0; i < 10; ++i) {
      const double a = u(rng), b = u(rng);
      const Eigen::Vector3d l(1 - a, a * (1 - b), a * b);
      const Eigen::Vector3d x = l[0] * piece[0] + l[1] * piece[1] + l[2] * piece[2];
      const Eigen::Vector3d expected(x.x(), x.y(), evaluate_cubic(piece_net(s.net(t), k), l).value);
      worst = std::max(worst, (set.patches[p].surface.evaluate(a, b) - expected).norm());
    }
    // And back: the cubic triangle is recovered from the bicubic control points.
    const CubicNet<Eigen::Vector3d> back = cubic_triangle_of(set.patches[p].surface);
    for (int m = 0; m < 10; ++m) EXPECT_NEAR(back[m].z(), piece_net(s.net(t), k)[m], 1e-12);
  }
  EXPECT_LT(worst, 1e-13);
  // Every interior split edge and every interior macro edge appears once in the adjacency.
  std::size_t interior_edges = 0;
  std::map<std::pair<int, int>, int> count;
  for (const Triangle& t : s.triangles())
    for (int k = 0; k < 3; ++k) ++count[std::minmax(t[k], t[(k + 1) % 3])];
  for (const auto& [e, c] : count) interior_edges += c == 2;
  EXPECT_EQ(set.adjacency.size(), 3 * s.triangles().size() + interior_edges);
}

TEST(HeightField, RejectsBadInput) {
  EXPECT_THROW(
      build_height_field({{0, 0, 1}, {1, 0, 2}, {2, 0, 3}}, TriangulationMethod::kDelaunay),
      InputError);
  EXPECT_THROW(build_height_field({{0, 0, 1}, {1, 0, 2}, {0, 1, 3}, {1, 0, 5}},
                                  TriangulationMethod::kDelaunay),
               InputError);
  // Problem 1's printed triangulation (1,2,3) (3,2,4) overlaps in the (x, y) plane.
  const std::vector<Eigen::Vector3d> plate = {{0, 0, 1}, {1, 1, 1}, {0, 1, 0}, {1, 0, 0}};
  EXPECT_THROW(build_height_field(plate, TriangulationMethod::kDelaunay, {{0, 1, 2}, {2, 1, 3}}),
               InputError);
  EXPECT_THROW(build_height_field(plate, TriangulationMethod::kDelaunay, {{0, 1, 7}}), InputError);
  EXPECT_THROW(estimate_gradients({{0, 0}, {1, 0}, {0, 1}}, {0, 1, 2}, {{0, 1, 3}}), InputError);
}

TEST(HeightField, GradientNeighboursAlongDelaunayEdgesAreTheNearest) {
  // Renka's GETNP search along the Delaunay edges against a brute-force 12-nearest fit: the
  // same neighbours, hence the same gradients, on random sites of a non-polynomial field.
  const auto points = random_data(300, 11, franke);
  std::vector<Eigen::Vector2d> sites;
  std::vector<double> values;
  for (const auto& p : points) sites.emplace_back(p.x(), p.y()), values.push_back(p.z());
  const auto gradients = estimate_gradients(sites, values, delaunay_triangulation(sites));
  double worst = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    std::vector<std::pair<double, int>> near;
    for (std::size_t j = 0; j < sites.size(); ++j)
      if (j != i) near.emplace_back((sites[j] - sites[i]).norm(), static_cast<int>(j));
    std::sort(near.begin(), near.end());
    near.resize(12);
    const double radius = 1.1 * near.back().first;
    Eigen::MatrixXd rows(12, 5);
    Eigen::VectorXd rhs(12);
    for (int r = 0; r < 12; ++r) {
      const auto [distance, j] = near[static_cast<std::size_t>(r)];
      const double w = (radius - distance) / (radius * distance);
      const Eigen::Vector2d d = sites[static_cast<std::size_t>(j)] - sites[i];
      rows.row(r) << d.x(), d.y(), d.x() * d.x() / 2, d.x() * d.y(), d.y() * d.y() / 2;
      rows.row(r) *= w;
      rhs[r] = w * (values[static_cast<std::size_t>(j)] - values[i]);
    }
    const Eigen::VectorXd x = rows.colPivHouseholderQr().solve(rhs);
    worst = std::max(worst, (gradients[i] - x.head<2>()).norm() / (1.0 + x.head<2>().norm()));
  }
  EXPECT_LT(worst, 1e-8);
}

TEST(HeightField, GradientsDoNotDependOnTheVisitingOrder) {
  // The same gradients, to the bit, whether the sites are visited in input order, reversed or
  // along a spatial sort; on a grid too, where many sites are equally near (ties go to the
  // lower input index, not to the earlier visited).
  std::vector<Eigen::Vector2d> grid_sites;
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 9; ++i) grid_sites.emplace_back(i / 8.0, j / 8.0);
  std::vector<Eigen::Vector2d> random_sites;
  for (const auto& p : random_data(300, 13, franke)) random_sites.emplace_back(p.x(), p.y());
  for (const auto& sites : {grid_sites, random_sites}) {
    std::vector<double> values;
    for (const auto& s : sites) values.push_back(franke(s.x(), s.y()));
    const std::vector<Triangle> delaunay = delaunay_triangulation(sites);
    const auto in_order = estimate_gradients(sites, values, delaunay);
    std::vector<int> reversed(sites.size());
    for (std::size_t k = 0; k < sites.size(); ++k)
      reversed[k] = static_cast<int>(sites.size() - 1 - k);
    std::vector<int> sorted = reversed;  // along x, then y
    std::sort(sorted.begin(), sorted.end(), [&](int a, int b) {
      return std::pair(sites[a].x(), sites[a].y()) < std::pair(sites[b].x(), sites[b].y());
    });
    EXPECT_EQ(estimate_gradients(sites, values, delaunay, reversed), in_order);
    EXPECT_EQ(estimate_gradients(sites, values, delaunay, sorted), in_order);
  }
  const std::vector<Eigen::Vector2d> three = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_THROW(estimate_gradients(three, {0, 1, 2}, {{0, 1, 2}}, {0, 1, 1}), InputError);
  EXPECT_THROW(estimate_gradients(three, {0, 1, 2}, {{0, 1, 2}}, {0, 1}), InputError);
}

TEST(HeightField, GradientsFromTheGridEqualThoseAlongDelaunayEdges) {
  // The grid search against GETNP on the Delaunay triangulation, gradients compared to the
  // bit: random sites; a lattice, where many sites are equally near (ties to the lower index
  // on both sides, also across the edges of the grid's cells); a thin strip; and a crowded
  // cluster beside sparse sites, whose crowded cells make the grid search give up and fall
  // back to GETNP; sites graded from sparse to very dense, and a dense square among sparse
  // sites, where the radius that the search takes over from the site before holds far too
  // many or too few (it grows, shrinks, or gives up).
  std::vector<std::vector<Eigen::Vector2d>> cases(6);
  for (const auto& p : random_data(5000, 17, franke)) cases[0].emplace_back(p.x(), p.y());
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) cases[1].emplace_back(i / 39.0, j / 39.0);
  for (const auto& p : random_data(2000, 19, franke)) cases[2].emplace_back(p.x(), 1e-3 * p.y());
  for (const auto& p : random_data(1000, 23, franke)) cases[3].emplace_back(p.x(), p.y());
  for (const auto& p : random_data(2000, 29, franke))
    cases[3].emplace_back(0.5 + 1e-4 * p.x(), 0.5 + 1e-4 * p.y());
  for (const auto& p : random_data(3000, 31, franke))
    cases[4].emplace_back(std::pow(p.x(), 4), p.y());
  for (const auto& p : random_data(1000, 37, franke)) cases[5].emplace_back(p.x(), p.y());
  for (const auto& p : random_data(5000, 41, franke))
    cases[5].emplace_back(0.4 + 0.2 * p.x(), 0.4 + 0.2 * p.y());
  for (const auto& sites : cases) {
    std::vector<double> values;
    for (const auto& s : sites) values.push_back(franke(s.x(), s.y()));
    const auto along_edges = estimate_gradients(sites, values, delaunay_triangulation(sites));
    const auto from_grid = estimate_gradients(sites, values);
    ASSERT_EQ(from_grid.size(), sites.size());
    for (std::size_t i = 0; i < sites.size(); ++i)
      ASSERT_EQ(from_grid[i], along_edges[i]) << "site " << i << " of " << sites.size();
  }
  EXPECT_THROW(estimate_gradients({{0, 0}, {1, 0}}, {0}), InputError);
  EXPECT_THROW(estimate_gradients({{0, 0}, {1, 0}, {0, INFINITY}}, {0, 1, 2}), InputError);
  EXPECT_THROW(build_height_field({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {NAN, 1, 1}},
                                  TriangulationMethod::kDelaunay),
               InputError);
}

// Sites whose box is wider than 1e154, where the box's area overflows: the grid's cells stay
// O(n) (they were 1e8 x 1e8, std::bad_alloc). The cluster's gradients are exact for its
// quadratic and the same as along the Delaunay edges.
TEST(HeightField, GradientsOfSitesSpreadBeyondTheSquareOfTheLargestDouble) {
  const auto f = [](double x, double y) { return 1 + 2 * x - 3 * y + x * x - x * y + 0.5 * y * y; };
  std::vector<Eigen::Vector2d> sites;
  std::vector<double> values;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      sites.emplace_back(0.2 * i + 0.01 * j, 0.2 * j);
      values.push_back(f(sites.back().x(), sites.back().y()));
    }
  const std::size_t cluster = sites.size();
  for (const Eigen::Vector2d& far :
       {Eigen::Vector2d(1e200, 0), Eigen::Vector2d(0, 1e200), Eigen::Vector2d(-1e300, 1e300)}) {
    sites.push_back(far);
    values.push_back(0);
  }
  const auto from_grid = estimate_gradients(sites, values);
  const auto along_edges = estimate_gradients(sites, values, delaunay_triangulation(sites));
  ASSERT_EQ(from_grid.size(), sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i)
    EXPECT_EQ(from_grid[i], along_edges[i]) << "site " << i;
  for (std::size_t i = 0; i < cluster; ++i) {
    const double x = sites[i].x(), y = sites[i].y();
    EXPECT_LE((from_grid[i] - Eigen::Vector2d(2 + 2 * x - y, -3 - x + y)).norm(), 1e-12)
        << "site " << i;
  }
}

TEST(ScatteredPoints, RefusesCoordinatesBeyond1e150) {
  const auto p = parse_scattered_points("1e150 -1e150 1e150\n0 0 0\n", "t.xyz");
  EXPECT_EQ(p.points[0], Eigen::Vector3d(1e150, -1e150, 1e150));
  for (const auto& [line, token] : std::vector<std::pair<std::string, std::string>>{
           {"2e150 0 0", "2e150"}, {"0 -1e200 0", "-1e200"}, {"0 0 1e300", "1e300"}}) {
    try {
      parse_scattered_points("0 0 0\n# far\n" + line + "\n", "t.xyz");
      ADD_FAILURE() << line << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                "t.xyz:3: '" + token +
                    "' is larger in magnitude than 1e150, where the squares of the distances "
                    "the fit uses overflow (scale the points down)");
    }
  }
}

// A folder was read as "no points" and /dev/zero never ended.
TEST(ScatteredPoints, ReadsOnlyRegularFiles) {
  const auto message = [](const std::filesystem::path& path) {
    try {
      read_scattered_points(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::filesystem::path folder = std::filesystem::temp_directory_path();
  EXPECT_EQ(message(folder), folder.string() + ": not a regular file (a folder or a device)");
  EXPECT_EQ(message("/dev/zero"), "/dev/zero: not a regular file (a folder or a device)");
  EXPECT_EQ(message(folder / "meshspline-no-such-points.xyz"),
            (folder / "meshspline-no-such-points.xyz").string() + ": no such file");
}

TEST(ScatteredPoints, ParsesAndReportsLines) {
  const auto p = parse_scattered_points("# header\n1 2 3\n\n  4\t5 6 # note\n", "t.xyz");
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(p.lines[1], 4);
  auto message = [](const std::string& text) {
    try {
      parse_scattered_points(text, "t.xyz");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("1 2 3\n1 2\n"), "t.xyz:2: expected 3 numbers (x y z), found 2");
  EXPECT_EQ(message("1 2 x3\n"), "t.xyz:1: 'x3' is not a number");
  EXPECT_EQ(message("1 2 nan\n"), "t.xyz:1: 'nan' is not a finite number");
  EXPECT_EQ(message("1 2 inf\n"), "t.xyz:1: 'inf' is not a finite number");
  EXPECT_EQ(message("# nothing\n"), "t.xyz: no points");
}

}  // namespace
}  // namespace meshspline::clough_tocher
