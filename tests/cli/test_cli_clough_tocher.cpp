// build --method ct and eval end to end: values against the function, gradients against
// central differences of eval's own values, surface points back at the data, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "run_cli.hpp"

namespace meshspline::test {
namespace {

const std::string kScattered = std::string(MESHSPLINE_TEST_DATA) + "/corpus/scattered/";

double franke(double x, double y) {
  return 0.75 * std::exp(-(std::pow(9 * x - 2, 2) + std::pow(9 * y - 2, 2)) / 4) +
         0.75 * std::exp(-std::pow(9 * x + 1, 2) / 49 - (9 * y + 1) / 10) +
         0.5 * std::exp(-(std::pow(9 * x - 7, 2) + std::pow(9 * y - 3, 2)) / 4) -
         0.2 * std::exp(-std::pow(9 * x - 4, 2) - std::pow(9 * y - 7, 2));
}

std::vector<std::vector<double>> rows(const std::string& text) {
  std::vector<std::vector<double>> r;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::vector<double> v;
    std::string token;
    while (l >> token) v.push_back(std::stod(token));
    r.push_back(v);
  }
  return r;
}

TEST(CliCloughTocher, HeightFieldBuildAndEval) {
  const auto dir = cli_scratch_dir();
  {
    std::ifstream in(kScattered + "franke100.xy");
    std::ofstream out(dir / "franke.xyz");
    std::string line;
    double x, y;
    while (std::getline(in, line))
      if (line[0] != '#' && std::istringstream(line) >> x >> y)
        out << x << ' ' << y << ' ' << franke(x, y) << '\n';
  }
  for (const char* triangulation : {"delaunay", "ddt"}) {
    const CliResult build =
        run_cli("build '" + (dir / "franke.xyz").string() + "' --method ct --triangulation " +
                triangulation + " -o '" + (dir / "f.msp").string() + "'");
    ASSERT_EQ(build.status, 0) << build.err;
    EXPECT_NE(build.out.find("thin-plate energy"), std::string::npos);
    const double h = 1e-6;
    {
      std::ofstream at(dir / "at.xy");
      for (int i = 1; i < 10; ++i)
        for (int j = 1; j < 10; ++j) {
          const double x = i / 10.0 + 0.013, y = j / 10.0 - 0.007;
          at << x << ' ' << y << '\n' << x + h << ' ' << y << '\n' << x - h << ' ' << y << '\n';
          at << x << ' ' << y + h << '\n' << x << ' ' << y - h << '\n';
        }
    }
    const CliResult eval =
        run_cli("eval '" + (dir / "f.msp").string() + "' --at '" + (dir / "at.xy").string() + "'");
    ASSERT_EQ(eval.status, 0) << eval.err;
    const auto r = rows(eval.out);
    ASSERT_EQ(r.size(), 81u * 5);
    for (std::size_t p = 0; p < r.size(); p += 5) {
      ASSERT_EQ(r[p].size(), 5u);
      EXPECT_NEAR(r[p][2], franke(r[p][0], r[p][1]), 0.05);
      EXPECT_NEAR(r[p][3], (r[p + 1][2] - r[p + 2][2]) / (2 * h), 1e-6 * (1 + std::abs(r[p][3])));
      EXPECT_NEAR(r[p][4], (r[p + 3][2] - r[p + 4][2]) / (2 * h), 1e-6 * (1 + std::abs(r[p][4])));
    }
  }
}

TEST(CliCloughTocher, StepAndIgesCarryTheExactPieces) {
  const auto dir = cli_scratch_dir();
  const std::string points = kScattered + "sharma_problem1.xyz";
  std::ofstream(dir / "at.xy") << "0.5 0.5\n0.25 0.75\n0.9 0.15\n0.3 0.31\n";
  std::vector<std::vector<double>> reference;
  for (const char* ext : {"msp", "step", "igs"}) {
    const std::string result = (dir / (std::string("p.") + ext)).string();
    ASSERT_EQ(run_cli("build '" + points + "' --method ct -o '" + result + "'").status, 0);
    const CliResult eval =
        run_cli("eval '" + result + "' --mode height --at '" + (dir / "at.xy").string() + "'");
    ASSERT_EQ(eval.status, 0) << eval.err;
    const auto r = rows(eval.out);
    ASSERT_EQ(r.size(), 4u);
    if (reference.empty()) reference = r;
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t d = 0; d < 5; ++d) EXPECT_NEAR(r[i][d], reference[i][d], 1e-12) << ext;
  }
}

TEST(CliCloughTocher, SurfaceThroughTheHullPointsWithTheGivenStrip) {
  const auto dir = cli_scratch_dir();
  {
    std::ofstream obj(dir / "strip.obj");
    for (int i = 0; i < 9; ++i) obj << "v 0 0 0\n";
    for (int i = 1; i <= 7; ++i) obj << "f " << i << ' ' << i + 1 << ' ' << i + 2 << '\n';
  }
  const CliResult build = run_cli(
      "build '" + kScattered + "sharma_problem2.xyz' --method ct --mode surface --faces '" +
      (dir / "strip.obj").string() + "' --triangulation ddt -o '" + (dir / "s.msp").string() + "'");
  ASSERT_EQ(build.status, 0) << build.err;
  const CliResult eval = run_cli("eval '" + (dir / "s.msp").string() + "' --at '" + kScattered +
                                 "sharma_problem2.xyz'");
  ASSERT_EQ(eval.status, 0) << eval.err;
  const auto r = rows(eval.out);
  const auto data = rows(slurp(kScattered + "sharma_problem2.xyz")
                             .substr(slurp(kScattered + "sharma_problem2.xyz").find("\n13.0")));
  ASSERT_EQ(r.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(r[i][d], data[i + 1][d], 1e-12);
    EXPECT_NEAR(std::hypot(r[i][3], std::hypot(r[i][4], r[i][5])), 1.0, 1e-12);
  }
}

TEST(CliCloughTocher, SectionsAtThePapersPlanes) {
  // Problem 1 resampled, cut at X, Y, Z = 0.1, 0.2, ..., 0.9 as in the paper.
  const auto dir = cli_scratch_dir();
  const std::string result = (dir / "p1.msp").string();
  ASSERT_EQ(run_cli("build '" + kScattered +
                    "sharma_problem1.xyz' --method ct --resample 11 --triangulation ddt -o '" +
                    result + "'")
                .status,
            0);
  const CliResult r =
      run_cli("sections '" + result + "' --x 0.1:0.9:0.1 --y 0.1:0.9:0.1 --z 0.1:0.9:0.1 --csv '" +
              (dir / "s.csv").string() + "' --svg '" + (dir / "s.svg").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("27 planes"), std::string::npos) << r.out;
  std::istringstream csv(slurp(dir / "s.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "axis,value,polyline,vertex,x,y,z");
  int rows_read = 0;
  std::set<std::string> planes;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 7u) << line;
    const int axis = f[0] == "X" ? 0 : f[0] == "Y" ? 1 : 2;
    EXPECT_NEAR(std::stod(f[4 + axis]), std::stod(f[1]), 1e-9) << line;
    planes.insert(f[0] + f[1]);
    ++rows_read;
  }
  EXPECT_EQ(planes.size(), 27u);
  EXPECT_GT(rows_read, 27 * 10);
  const std::string svg = slurp(dir / "s.svg");
  for (const char* title : {"Body plan", "Profile", "Waterlines"})
    EXPECT_NE(svg.find(title), std::string::npos);
  EXPECT_EQ(
      run_cli("sections '" + result + "' --x 0.9:0.1:0.1 --csv '" + (dir / "t.csv").string() + "'")
          .status,
      1);
}

TEST(CliCloughTocher, BadInputIsAnErrorNamingTheLine) {
  const auto dir = cli_scratch_dir();
  std::ofstream(dir / "bad.xyz") << "0 0 0\n1 0 0\n0 1 zero\n";
  CliResult r = run_cli("build '" + (dir / "bad.xyz").string() + "' --method ct -o '" +
                        (dir / "x.msp").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.xyz:3: 'zero' is not a number"), std::string::npos) << r.err;
  std::ofstream(dir / "faces.obj") << "v 0 0 0\nv 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\nf 3 2 4\n";
  r = run_cli("build '" + kScattered + "sharma_problem1.xyz' --method ct --faces '" +
              (dir / "faces.obj").string() + "' -o '" + (dir / "x.msp").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("overlaps"), std::string::npos) << r.err;
  {
    std::ofstream far(dir / "far.obj");
    for (int i = 0; i < 10; ++i) far << "v 0 0 0\n";
    far << "f 1 2 9\n";
  }
  r = run_cli("build '" + kScattered + "sharma_problem1.xyz' --method ct --faces '" +
              (dir / "far.obj").string() + "' -o '" + (dir / "x.msp").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("uses vertex 9 but there are 4 points"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.msp"));
}

}  // namespace
}  // namespace meshspline::test
