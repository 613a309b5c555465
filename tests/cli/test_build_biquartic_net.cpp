// build --method biquartic names the candidate curve net it kept (docs/biquartic.md, "Candidate
// nets"); the test builds the four candidates itself, in the documented order, and folds each.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "biquartic/biquartic_build.hpp"
#include "biquartic/curve_net.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"
#include "run_cli.hpp"

namespace meshspline {
namespace {

using test::cli_scratch_dir;
using test::CliResult;
using test::run_cli;

std::string corpus(const std::string& name) {
  return std::string(MESHSPLINE_TEST_DATA) + "/corpus/" + name;
}

struct Candidate {
  biquartic::TangentLength length;
  bool curvature_conditions;  // asked for
};

// Arc rule with and without the curvature conditions, then chord lengths with and without.
constexpr std::array<Candidate, 4> kCandidates = {{{biquartic::TangentLength::kArc, true},
                                                   {biquartic::TangentLength::kArc, false},
                                                   {biquartic::TangentLength::kChord, true},
                                                   {biquartic::TangentLength::kChord, false}}};

struct CandidateResult {
  bool chord = false;
  bool curvature_conditions = false;  // met
  std::size_t folds = 0;
};

std::vector<CandidateResult> candidates(const std::string& path) {
  const PolyMesh mesh(read_polygon_soup(path));
  const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh).normals;
  std::vector<CandidateResult> results;
  for (const Candidate& c : kCandidates) {
    biquartic::BiquarticBuild build;
    build.net = biquartic::build_curve_net(mesh, normals, c.curvature_conditions, c.length);
    biquartic::add_patches(mesh, biquartic::PatchKind::kBiquartic, build);
    results.push_back({c.length == biquartic::TangentLength::kChord, build.net.curvature_conditions,
                       build.folds.size()});
  }
  return results;
}

// The first candidate without folds, else the first with the fewest.
std::size_t kept(const std::vector<CandidateResult>& results) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (results[k].folds == 0) return k;
    if (results[k].folds < results[best].folds) best = k;
  }
  return best;
}

std::string net_line(const CandidateResult& net) {
  const std::string conditions =
      net.curvature_conditions ? "odd-valence curvature conditions" : "no curvature conditions";
  const std::string which = net.folds == 0 ? "the first of the 4 candidate nets without folds"
                                           : "fewest folds: " + std::to_string(net.folds) +
                                                 (net.folds == 1 ? " patch" : " patches") +
                                                 "; every candidate net folds";
  return std::string("  curve net: ") + (net.chord ? "chord" : "arc") + " tangent lengths, " +
         conditions + " (" + which + ")\n";
}

// The build's summary, which must come from the mesh as it is (one patch per face, not
// quadrangulated), the mesh the candidates above are built on.
std::string summary(const std::string& path) {
  const CliResult r = run_cli("build '" + path + "' --method biquartic -o '" +
                              (cli_scratch_dir() / "net.msp").string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string faces = std::to_string(read_polygon_soup(path).faces.size());
  EXPECT_NE(r.out.find(faces + " faces -> " + faces + " biquartic patches"), std::string::npos)
      << r.out;
  return r.out;
}

// cubesphere_4 keeps the first net (arc rule, curvature conditions met).
TEST(BuildBiquarticNet, FirstCandidateKeptWhenItDoesNotFold) {
  const std::string path = corpus("generated/cubesphere_4.obj");
  const std::vector<CandidateResult> results = candidates(path);
  ASSERT_EQ(kept(results), 0u);
  EXPECT_FALSE(results[0].chord);
  EXPECT_TRUE(results[0].curvature_conditions);
  const std::string out = summary(path);
  EXPECT_NE(out.find(net_line(results[0])), std::string::npos) << out;
  EXPECT_NE(out.find("curve net: arc tangent lengths, odd-valence curvature conditions (the "
                     "first of the 4 candidate nets without folds)"),
            std::string::npos)
      << out;
}

// catmark_toroidal_tet folds on both arc-rule nets (12 of its 24 patches) and keeps the chord
// net with the curvature conditions.
TEST(BuildBiquarticNet, ChordNetKeptWhereTheArcNetsFold) {
  const std::string path = corpus("real/catmark_toroidal_tet.obj");
  const std::vector<CandidateResult> results = candidates(path);
  EXPECT_EQ(results[0].folds, 12u);
  EXPECT_EQ(results[1].folds, 12u);
  ASSERT_EQ(kept(results), 2u);
  EXPECT_TRUE(results[2].curvature_conditions);
  const std::string out = summary(path);
  EXPECT_NE(out.find(net_line(results[2])), std::string::npos) << out;
  EXPECT_NE(out.find("curve net: chord tangent lengths, odd-valence curvature conditions"),
            std::string::npos)
      << out;
}

// catmark_lefthanded folds on every candidate: the summary gives the fewest folds.
TEST(BuildBiquarticNet, FewestFoldsKeptWhenEveryCandidateFolds) {
  const std::string path = corpus("real/catmark_lefthanded.obj");
  const std::vector<CandidateResult> results = candidates(path);
  for (const CandidateResult& c : results) EXPECT_GT(c.folds, 0u);
  const CandidateResult& net = results[kept(results)];
  const std::string out = summary(path);
  EXPECT_NE(out.find(net_line(net)), std::string::npos) << out;
  EXPECT_NE(out.find("every candidate net folds"), std::string::npos) << out;
}

}  // namespace
}  // namespace meshspline
