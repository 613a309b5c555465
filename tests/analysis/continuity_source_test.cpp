// The continuity check of a PatchSource: the report of the PatchSet overloads bit for bit, on
// corpus builds of every kind and in any face order, while the source never has more than two
// patches alive per thread (also when it runs oneTBB work itself), one while the sides waiting for
// their boundary's other patch fit their cap, and makes each patch at most twice then; boundary
// gaps and a knot line's jump against the spline evaluated directly.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <functional>
#include <numeric>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "analysis/parallel_patch_check.hpp"
#include "analysis/streamed_check.hpp"
#include "analysis/surface_sample.hpp"
#include "analysis/test_patches.hpp"
#include "meshspline/biquartic.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/error.hpp"
#include "meshspline/patch_source.hpp"
#include "spline/surface_refinement.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

using Vec = Eigen::Vector3d;

// The patches of a PatchSet, each handed out as a fresh copy (as a source that makes its
// patches does), counting the copies made and the most alive at once. A copy returned by
// patch() is counted alive for good: its lifetime is out of the source's sight.
class CountingSource final : public PatchSource {
 public:
  explicit CountingSource(const PatchSet& set) : set_(set) {}

  const std::string& method() const override { return set_.method; }
  std::size_t size() const override { return set_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return set_.adjacency; }
  Patch patch(PatchId id) const override {
    ++made_;
    raise_alive(1);
    return set_.patches[id.index()];
  }
  void visit(PatchId id, const std::function<void(const Patch&)>& use) const override {
    ++made_;
    const Patch copy = set_.patches[id.index()];
    raise_alive(1);
    use(copy);
    --alive_;
  }

  int made() const { return made_; }
  int most_alive() const { return most_alive_; }

 private:
  void raise_alive(int n) const {
    const int now = alive_ += n;
    int most = most_alive_;
    while (now > most && !most_alive_.compare_exchange_weak(most, now)) {
    }
  }

  const PatchSet& set_;
  mutable std::atomic<int> made_ = 0;
  mutable std::atomic<int> alive_ = 0;
  mutable std::atomic<int> most_alive_ = 0;
};

// Patches alive on the calling thread (ParallelMakingSource).
thread_local int alive_on_this_thread = 0;

// The patches of a PatchSet, each checked in parallel (ParallelPatchCheck) before it is handed
// out, counting the patches alive on each thread: from their copy in patch() to the end of
// visit().
class ParallelMakingSource final : public PatchSource {
 public:
  explicit ParallelMakingSource(const PatchSet& set) : set_(set) {}

  const std::string& method() const override { return set_.method; }
  std::size_t size() const override { return set_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return set_.adjacency; }
  Patch patch(PatchId id) const override {
    Patch made = set_.patches[id.index()];
    const int now = ++alive_on_this_thread;
    int most = most_on_a_thread_;
    while (now > most && !most_on_a_thread_.compare_exchange_weak(most, now)) {
    }
    check_(made.surface, id.index());
    return made;
  }
  void visit(PatchId id, const std::function<void(const Patch&)>& use) const override {
    const Patch made = patch(id);
    use(made);
    --alive_on_this_thread;
  }

  int most_on_a_thread() const { return most_on_a_thread_; }
  int begun_while_making() const { return check_.begun_inside_another(); }

 private:
  const PatchSet& set_;
  testing::ParallelPatchCheck check_{12};
  mutable std::atomic<int> most_on_a_thread_ = 0;
};

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

// Jumps or JumpLocations.
template <class Measures>
void expect_same_measures(const Measures& a, const Measures& b) {
  EXPECT_EQ(bits(a.g0), bits(b.g0));
  EXPECT_EQ(bits(a.g1), bits(b.g1));
  EXPECT_EQ(bits(a.g2_abs), bits(b.g2_abs));
  EXPECT_EQ(bits(a.g2_rel), bits(b.g2_rel));
}

// The fields BoundaryContinuity and KnotLineContinuity share.
template <class Curve>
void expect_same_curve(const Curve& a, const Curve& b) {
  EXPECT_EQ(a.samples, b.samples);
  expect_same_measures(a.max, b.max);
  expect_same_measures(a.at, b.at);
  EXPECT_EQ(a.unmeasured_g1, b.unmeasured_g1);
  EXPECT_EQ(a.unmeasured_g2, b.unmeasured_g2);
}

void expect_same(const PatchBoundary& a, const PatchBoundary& b) {
  EXPECT_EQ(a.patch, b.patch);
  EXPECT_EQ(a.side, b.side);
}

void expect_same(const std::vector<PatchBoundary>& a, const std::vector<PatchBoundary>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expect_same(a[i], b[i]);
}

void expect_same(const Extreme& a, const Extreme& b) {
  EXPECT_EQ(bits(a.value), bits(b.value));
  EXPECT_EQ(a.index, b.index);
}

// Every field of the two reports, doubles bit for bit.
void expect_identical(const ContinuityReport& a, const ContinuityReport& b) {
  EXPECT_EQ(bits(a.diagonal), bits(b.diagonal));
  EXPECT_EQ(a.patches, b.patches);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.adjacency, b.adjacency);
  ASSERT_EQ(a.boundaries.size(), b.boundaries.size());
  for (std::size_t i = 0; i < a.boundaries.size(); ++i) {
    SCOPED_TRACE("boundary " + std::to_string(i));
    const BoundaryContinuity &x = a.boundaries[i], &y = b.boundaries[i];
    expect_same(x.a, y.a);
    expect_same(x.b, y.b);
    EXPECT_EQ(x.reversed, y.reversed);
    expect_same_curve(x, y);
  }
  expect_same(a.unmatched, b.unmatched);
  expect_same(a.multiply_matched, b.multiply_matched);
  expect_same(a.degenerate, b.degenerate);
  EXPECT_EQ(a.orientation_conflicts, b.orientation_conflicts);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    SCOPED_TRACE("vertex " + std::to_string(i));
    const VertexContinuity &x = a.vertices[i], &y = b.vertices[i];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(x.position[k]), bits(y.position[k]));
    ASSERT_EQ(x.corners.size(), y.corners.size());
    for (std::size_t c = 0; c < x.corners.size(); ++c) {
      EXPECT_EQ(x.corners[c].patch, y.corners[c].patch);
      EXPECT_EQ(x.corners[c].corner, y.corners[c].corner);
    }
    expect_same_measures(x.spread, y.spread);
    EXPECT_EQ(x.unmeasured_g1, y.unmeasured_g1);
    EXPECT_EQ(x.unmeasured_g2, y.unmeasured_g2);
  }
  ASSERT_EQ(a.knot_lines.size(), b.knot_lines.size());
  for (std::size_t i = 0; i < a.knot_lines.size(); ++i) {
    SCOPED_TRACE("knot line " + std::to_string(i));
    const KnotLineContinuity &x = a.knot_lines[i], &y = b.knot_lines[i];
    EXPECT_EQ(x.patch, y.patch);
    EXPECT_EQ(x.direction, y.direction);
    EXPECT_EQ(bits(x.knot), bits(y.knot));
    EXPECT_EQ(x.multiplicity, y.multiplicity);
    expect_same_curve(x, y);
  }
  ASSERT_EQ(a.interpolation.has_value(), b.interpolation.has_value());
  if (a.interpolation) {
    const InterpolationReport &x = *a.interpolation, &y = *b.interpolation;
    EXPECT_EQ(x.vertices, y.vertices);
    EXPECT_EQ(bits(x.position_max), bits(y.position_max));
    EXPECT_EQ(x.position_worst, y.position_worst);
    EXPECT_EQ(x.has_normals, y.has_normals);
    EXPECT_EQ(bits(x.normal_max), bits(y.normal_max));
    EXPECT_EQ(x.normal_worst, y.normal_worst);
    EXPECT_EQ(x.unmeasured_normals, y.unmeasured_normals);
  }
  const ContinuityMaxima &x = a.maxima, &y = b.maxima;
  for (const auto member :
       {&ContinuityMaxima::g0, &ContinuityMaxima::g1, &ContinuityMaxima::g2_abs,
        &ContinuityMaxima::g2_rel, &ContinuityMaxima::vertex_g0, &ContinuityMaxima::vertex_g1,
        &ContinuityMaxima::vertex_g2_abs, &ContinuityMaxima::vertex_g2_rel,
        &ContinuityMaxima::interior_g0, &ContinuityMaxima::interior_g1,
        &ContinuityMaxima::interior_g2_abs, &ContinuityMaxima::interior_g2_rel}) {
    expect_same(x.*member, y.*member);
  }
}

// A result with the mesh it interpolates (empty positions: checked without interpolation).
struct Case {
  std::string name;
  PatchSet set;
  std::vector<Vec> positions;
  std::vector<Vec> normals;
  ContinuityOptions options;
};

Case coons_case(const std::string& mesh_name, CoonsContinuity continuity) {
  CoonsOptions options;
  options.continuity = continuity;
  const PolyMesh mesh(test::corpus_soup(mesh_name));
  return {mesh_name,
          test::build_corpus_coons(mesh_name, options).patches,
          mesh.positions(),
          vertex_normals(mesh).normals,
          {}};
}

Case biquartic_case(const std::string& mesh_name) {
  const PolyMesh mesh(test::corpus_soup(mesh_name));
  return {mesh_name + " biquartic",
          build_biquartic_surface(mesh).patches,
          mesh.positions(),
          vertex_normals(mesh).normals,
          {}};
}

ContinuityReport check_case(const Case& c, const PatchSource& source) {
  if (c.positions.empty()) return check_continuity(source, c.options);
  return check_continuity(source, c.positions, c.normals, c.options);
}

ContinuityReport check_case(const Case& c) {
  if (c.positions.empty()) return check_continuity(c.set, c.options);
  return check_continuity(c.set, c.positions, c.normals, c.options);
}

// With at most waiting_bytes of side samples waiting for their boundary's other patch.
ContinuityReport check_case(const Case& c, const PatchSource& source, std::size_t waiting_bytes,
                            analysis::SecondPassFigures& figures) {
  std::optional<std::span<const Vec>> positions;
  if (!c.positions.empty()) positions = c.positions;
  return analysis::check_continuity(source, positions, c.normals, c.options, waiting_bytes,
                                    figures);
}

// Patches on a boundary between two patches (each made in the second pass).
int patches_on_boundaries_between_two(const ContinuityReport& report) {
  std::vector<char> on(static_cast<std::size_t>(report.patches), 0);
  for (const BoundaryContinuity& b : report.boundaries) {
    if (b.a.patch != b.b.patch) on[b.a.patch.index()] = on[b.b.patch.index()] = 1;
  }
  return static_cast<int>(std::count(on.begin(), on.end(), 1));
}

// The source's report equals the PatchSet's on 1 and 2 threads; one patch alive per thread (no
// boundary's partner is made beside it while the waiting sides fit their cap, as on these sets);
// one make per patch in the first pass and at most one more in the second.
void expect_bounded_and_identical(const Case& c) {
  SCOPED_TRACE(c.name);
  ASSERT_FALSE(c.set.patches.empty());
  const ContinuityReport expected = check_case(c);
  const int patches = static_cast<int>(c.set.patches.size());
  for (int threads : {1, 2}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    const CountingSource source(c.set);
    expect_identical(check_case(c, source), expected);
    EXPECT_LE(source.most_alive(), threads);
    EXPECT_GE(source.made(), patches + patches_on_boundaries_between_two(expected));
    EXPECT_LE(source.made(), 2 * patches);
    const std::string on = "_" + std::to_string(threads) + "_threads";
    ::testing::Test::RecordProperty("makes_per_patch" + on,
                                    std::to_string(static_cast<double>(source.made()) / patches));
    ::testing::Test::RecordProperty("most_alive" + on, source.most_alive());
  }
  expect_identical(check_case(c), expected);
}

TEST(ContinuitySource, G2CoonsOfACorpusMeshWithInterpolation) {
  const Case c = coons_case("generated/torus_10x8.obj", CoonsContinuity::kG2);
  ASSERT_EQ(c.set.patches.size(), 80u);
  ASSERT_FALSE(c.set.adjacency.empty());
  expect_bounded_and_identical(c);
}

TEST(ContinuitySource, G1CoonsWithKnotLines) {
  const Case c = coons_case("real/catmark_lefthanded.obj", CoonsContinuity::kG1);
  ASSERT_FALSE(check_case(c).knot_lines.empty());
  expect_bounded_and_identical(c);
}

TEST(ContinuitySource, BiquarticOfAClosedMesh) {
  expect_bounded_and_identical(biquartic_case("generated/cubesphere_2.obj"));
}

// A thread waiting in the source's own parallel_for must not start other patches of the check
// meanwhile, so the bound of two alive per thread holds whatever the source does. On 2 threads
// oneTBB does not hand such a thread other work (a thief takes the oldest task, an outer one,
// first); with 16 it does, without isolation, in about 3 of 10 checks of this torus (4 alive on a
// thread). Checked with no side allowed to wait (every boundary's partner made beside its first
// patch: two alive) and with the usual cap (one alive).
TEST(ContinuitySource, ASourceRunningOneTbbWorkStaysWithinTwoPatchesPerThread) {
  const Case c = coons_case("generated/torus_20x16.obj", CoonsContinuity::kG2);
  const ContinuityReport expected = check_case(c);
  for (const auto& [threads, runs] : {std::pair{2, 1}, std::pair{16, 6}}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    tbb::task_arena arena(threads);
    for (int run = 0; run < testing::schedule_runs(runs); ++run) {
      for (const std::size_t waiting_bytes : {std::size_t{0}, analysis::kWaitingSidesBytes}) {
        SCOPED_TRACE(std::to_string(threads) + " threads, run " + std::to_string(run) + ", cap " +
                     std::to_string(waiting_bytes) + " B");
        const ParallelMakingSource source(c.set);
        analysis::SecondPassFigures figures;
        arena.execute(
            [&] { expect_identical(check_case(c, source, waiting_bytes, figures), expected); });
        EXPECT_EQ(source.begun_while_making(), 0);
        // A boundary's two patches where its partner is made, else one; no more.
        EXPECT_EQ(source.most_on_a_thread(), waiting_bytes == 0 ? 2 : 1);
      }
    }
  }
}

// A boundary's measures as the checker defines them, from its two patches sampled here: side a's
// sample i against side b's sample i (t meets t) or n - 1 - i (reversed), the largest of each
// measure and its first t.
BoundaryContinuity measured_directly(const PatchSet& set, const BoundaryContinuity& boundary,
                                     double diagonal) {
  const int n = boundary.samples;
  const BSplineSurface& a = set.patches[boundary.a.patch.index()].surface;
  const BSplineSurface& b = set.patches[boundary.b.patch.index()].surface;
  BoundaryContinuity result;
  result.samples = n;
  const auto raise = [](double value, double t, double& max, double& at) {
    if (value > max) {
      max = value;
      at = t;
    }
  };
  for (int i = 0; i < n; ++i) {
    const analysis::SampleJumps jumps = analysis::measure_jumps(
        analysis::side_sample(a, boundary.a.side, i, n),
        analysis::side_sample(b, boundary.b.side, boundary.reversed ? n - 1 - i : i, n),
        boundary.reversed ? 1.0 : -1.0, diagonal);
    const double t = i == n - 1 ? 1.0 : static_cast<double>(i) / (n - 1);
    raise(jumps.g0, t, result.max.g0, result.at.g0);
    if (jumps.g1) {
      raise(*jumps.g1, t, result.max.g1, result.at.g1);
    } else {
      ++result.unmeasured_g1;
    }
    if (jumps.g2_abs) {
      raise(*jumps.g2_abs, t, result.max.g2_abs, result.at.g2_abs);
      raise(*jumps.g2_rel, t, result.max.g2_rel, result.at.g2_rel);
    } else {
      ++result.unmeasured_g2;
    }
  }
  return result;
}

// The faces of a torus in a random order, so that the second pass meets the two patches of a
// boundary in no particular order and on two threads in either: the streamed report equals the
// held one bit for bit whether no side may wait (every partner made beside its first patch), 5
// may (some wait, the others' partners are made) or the usual 64 MiB may (all wait), and every
// boundary's measures equal those of its two sides sampled here in the checker's fixed order.
TEST(ContinuitySource, PermutedFacesGiveTheHeldReportForAnyCapAndThreadCount) {
  const PolygonSoup read = test::corpus_soup("generated/torus_20x16.obj");
  std::vector<std::size_t> order(read.faces.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937(20261213));
  PolygonSoup soup = read;
  for (std::size_t f = 0; f < order.size(); ++f) {
    soup.faces[f] = read.faces[order[f]];
    soup.corner_normals[f] = read.corner_normals[order[f]];
    soup.face_lines[f] = read.face_lines[order[f]];
  }
  const PolyMesh mesh(soup);
  const Case c{"permuted torus",
               build_coons_surface(mesh).patches,
               mesh.positions(),
               vertex_normals(mesh).normals,
               {}};
  const ContinuityReport expected = check_case(c);
  const int patches = static_cast<int>(c.set.patches.size());
  const int boundaries = static_cast<int>(expected.boundaries.size());
  ASSERT_EQ(patches, 320);
  ASSERT_EQ(boundaries, 640);
  for (int e = 0; e < boundaries; ++e) {
    SCOPED_TRACE("boundary " + std::to_string(e));
    const BoundaryContinuity& b = expected.boundaries[e];
    ASSERT_NE(b.a.patch, b.b.patch);
    expect_same_curve(b, measured_directly(c.set, b, expected.diagonal));
  }
  const std::size_t side_bytes = 33 * sizeof(analysis::SurfaceSample);
  for (const int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    for (const std::size_t waiting_bytes :
         {std::size_t{0}, 5 * side_bytes, analysis::kWaitingSidesBytes}) {
      SCOPED_TRACE(std::to_string(threads) + " threads, cap " + std::to_string(waiting_bytes) +
                   " B");
      const CountingSource source(c.set);
      analysis::SecondPassFigures figures;
      expect_identical(check_case(c, source, waiting_bytes, figures), expected);
      EXPECT_EQ(figures.cap, waiting_bytes / side_bytes);
      EXPECT_LE(figures.most_waiting, figures.cap);
      EXPECT_EQ(figures.most_waiting_bytes, figures.most_waiting * side_bytes);
      // Each patch once in either pass, and the partners made beside another.
      EXPECT_EQ(source.made(), 2 * patches + static_cast<int>(figures.partner_makes));
      if (figures.cap == 0) {
        EXPECT_EQ(figures.partner_makes, static_cast<std::size_t>(boundaries));
        EXPECT_LE(source.most_alive(), 2 * threads);
      } else if (figures.cap == 5) {
        EXPECT_EQ(figures.most_waiting, 5u);
        EXPECT_GT(figures.partner_makes, 0u);
        EXPECT_LT(figures.partner_makes, static_cast<std::size_t>(boundaries));
      } else {
        EXPECT_EQ(figures.partner_makes, 0u);
        EXPECT_GT(figures.most_waiting, 0u);
        EXPECT_LE(source.most_alive(), threads);
      }
      const std::string on = "_cap_" + std::to_string(figures.cap) + "_" + std::to_string(threads);
      ::testing::Test::RecordProperty("most_waiting" + on, std::to_string(figures.most_waiting));
      ::testing::Test::RecordProperty("partner_makes" + on, std::to_string(figures.partner_makes));
    }
  }
}

TEST(ContinuitySource, GeometricMatchingWithoutAdjacency) {
  Case c = coons_case("generated/cutcube.obj", CoonsContinuity::kG2);
  c.set.adjacency.clear();
  c.positions.clear();
  c.normals.clear();
  const ContinuityReport report = check_case(c);
  ASSERT_EQ(report.adjacency, AdjacencySource::kGeometric);
  ASSERT_FALSE(report.boundaries.empty());
  expect_bounded_and_identical(c);
}

TEST(ContinuitySource, OpenMeshWithUnmatchedSides) {
  const Case c = biquartic_case("real/cube_fholes.obj");
  ASSERT_FALSE(check_case(c).unmatched.empty());
  expect_bounded_and_identical(c);
}

TEST(ContinuitySource, CollapsedSideNamedByNoAdjacencyIsDegenerate) {
  // Triangle T(u, v) = v (2u - 1, 1, 0), whose south side is a point, beside a parallelogram.
  Case c;
  c.name = "triangle and quad";
  c.set.patches = {testing::patch_of(testing::bezier_patch(
                       {{Vec(0, 0, 0), Vec(-1, 1, 0)}, {Vec(0, 0, 0), Vec(1, 1, 0)}})),
                   testing::patch_of(testing::bezier_patch(
                       {{Vec(0, 0, 0), Vec(1, 1, 0)}, {Vec(1, -1, 0), Vec(2, 0, 0)}}))};
  c.set.adjacency = {testing::meet(0, PatchSide::kEast, 1, PatchSide::kWest)};
  const ContinuityReport report = check_case(c);
  ASSERT_EQ(report.degenerate.size(), 1u);
  EXPECT_EQ(report.unmatched.size(), 5u);
  expect_bounded_and_identical(c);
}

// Point at t in [0, 1] along a side, counter-clockwise (south: u up, east: v up, north: u down,
// west: v down), evaluated here rather than by the checker.
Vec side_point(const BSplineSurface& s, PatchSide side, double t) {
  const double u0 = s.u_start(), u1 = s.u_end(), v0 = s.v_start(), v1 = s.v_end();
  switch (side) {
    case PatchSide::kSouth:
      return s.evaluate(u0 + t * (u1 - u0), v0);
    case PatchSide::kEast:
      return s.evaluate(u1, v0 + t * (v1 - v0));
    case PatchSide::kNorth:
      return s.evaluate(u1 - t * (u1 - u0), v1);
    case PatchSide::kWest:
      break;
  }
  return s.evaluate(u0, v1 - t * (v1 - v0));
}

// The two passes must measure each boundary with the patches it names: with one patch lifted off
// the surface, the G0 gap of every boundary equals the largest distance between its sides'
// samples computed directly, large on the lifted patch's four boundaries and zero elsewhere.
TEST(ContinuitySource, BoundaryGapsEqualTheDistancesBetweenTheNamedSides) {
  PatchSet set = test::build_corpus_coons("generated/torus_10x8.obj").patches;
  const std::size_t lifted = 37;
  const BSplineSurface& s = set.patches[lifted].surface;
  std::vector<Vec> points = s.control_points();
  for (Vec& p : points) p += Vec(0, 0, 1e-3);
  set.patches[lifted].surface = BSplineSurface(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(),
                                               s.count_u(), s.count_v(), points);
  const CountingSource source(set);
  const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  const ContinuityReport report = check_continuity(source);
  ASSERT_EQ(report.boundaries.size(), set.adjacency.size());
  int touching = 0;
  for (std::size_t e = 0; e < report.boundaries.size(); ++e) {
    const BoundaryContinuity& b = report.boundaries[e];
    const int n = b.samples;
    double gap = 0;
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / (n - 1);
      const Vec pa = side_point(set.patches[b.a.patch.index()].surface, b.a.side, t);
      const Vec pb =
          side_point(set.patches[b.b.patch.index()].surface, b.b.side, b.reversed ? 1 - t : t);
      gap = std::max(gap, (pa - pb).norm() / report.diagonal);
    }
    EXPECT_NEAR(b.max.g0, gap, 1e-12) << "boundary " << e;
    if (b.a.patch.index() == lifted || b.b.patch.index() == lifted) {
      ++touching;
      EXPECT_NEAR(b.max.g0 * report.diagonal, 1e-3, 1e-9) << "boundary " << e;
    } else {
      EXPECT_LT(b.max.g0, 1e-12) << "boundary " << e;
    }
  }
  EXPECT_EQ(touching, 4);
}

// The knot lines' figures, checked against the spline itself: one g2 torus patch made C1 only
// across u = 1/3 (the knot raised to multiplicity 10 of degree 11, the same surface), then its
// control row 10 moved by d. That row's basis function N_10 is C1 at 1/3 with
// N_10''(1/3+) - N_10''(1/3-) = 1980 (scipy.interpolate.BSpline on these knots), and
// sum_j N_j(v) = 1, so the move adds d N_10(u) and S_uu jumps by exactly 1980 d along the line.
// Only II_uu jumps, by k = 1980 d . n, so the shape operators differ by I^-1 diag(k, 0), whose
// spectral norm is |k| G / (E G - F^2) = |k| / |S_u - (S_u . S_v / S_v . S_v) S_v|^2.
TEST(ContinuitySource, KnotLineJumpEqualsTheOneOfTheMovedControlRow) {
  PatchSet set = test::build_corpus_coons("generated/torus_10x8.obj").patches;
  const std::size_t broken = 37;
  const BSplineSurface g2 = set.patches[broken].surface;
  ASSERT_EQ(g2.degree_u(), 11);
  const double knot = g2.knots_u()[12];  // the first interior knot, 1/3, of multiplicity 9
  ASSERT_NEAR(knot, 1.0 / 3.0, 1e-15);
  const std::vector<double> once = {knot};
  const BSplineSurface c1 = spline::refine_knots_u(g2, once);
  ASSERT_EQ(std::count(c1.knots_u().begin(), c1.knots_u().end(), knot), 10);
  ASSERT_EQ(c1.count_u(), 31);

  const int row = 10;
  const double diagonal = check_continuity(set).diagonal;
  const SurfacePartials mid = c1.derivatives(knot, 0.5, 1, 1);
  const Vec mid_normal = mid(1, 0).cross(mid(0, 1)).normalized();
  const Vec d = 1e-3 * diagonal * mid_normal;
  std::vector<Vec> points = c1.control_points();
  for (int j = 0; j < c1.count_v(); ++j) points[row * c1.count_v() + j] += d;
  const BSplineSurface moved(c1.degree_u(), c1.degree_v(), c1.knots_u(), c1.knots_v(), c1.count_u(),
                             c1.count_v(), points);

  for (const bool move : {false, true}) {
    SCOPED_TRACE(move ? "row moved" : "knot inserted only");
    set.patches[broken].surface = move ? moved : c1;
    const CountingSource source(set);
    const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    const ContinuityReport report = check_continuity(source);
    ASSERT_EQ(report.knot_lines.size(), 1u);  // the other patches are C2 inside
    const KnotLineContinuity& line = report.knot_lines.front();
    EXPECT_EQ(line.patch, PatchId(broken));
    EXPECT_EQ(line.direction, 0);
    EXPECT_EQ(line.knot, knot);
    EXPECT_EQ(line.multiplicity, 10);
    EXPECT_EQ(line.unmeasured_g2, 0);
    EXPECT_LT(line.max.g0, 1e-14);
    EXPECT_LT(line.max.g1, 1e-10);

    // The jump at the checker's samples v_i = i / (n - 1), from the evaluator either side.
    const BSplineSurface& s = set.patches[broken].surface;
    double jump = 0;
    for (int i = 0; i < line.samples; ++i) {
      const double v = i == line.samples - 1 ? 1.0 : static_cast<double>(i) / (line.samples - 1);
      const KnotSide side_v = i == line.samples - 1 ? KnotSide::kLeft : KnotSide::kRight;
      const SurfacePartials left = s.derivatives(knot, v, 2, 1, KnotSide::kLeft, side_v);
      const SurfacePartials right = s.derivatives(knot, v, 2, 1, KnotSide::kRight, side_v);
      const Vec s_uu_jump = right(2, 0) - left(2, 0);
      EXPECT_LT((right(1, 0) - left(1, 0)).norm(), 1e-9 * right(1, 0).norm()) << "v " << v;
      EXPECT_LT((s_uu_jump - (move ? Vec(1980.0 * d) : Vec::Zero())).norm(), 1e-8 * 1980 * d.norm())
          << "v " << v;
      const Vec su = right(1, 0), sv = right(0, 1);
      const Vec su_across = su - su.dot(sv) / sv.squaredNorm() * sv;
      jump = std::max(jump,
                      std::abs(s_uu_jump.dot(su.cross(sv).normalized())) / su_across.squaredNorm());
    }
    if (move) {
      EXPECT_NEAR(line.max.g2_abs, jump, 1e-9 * jump);
      ::testing::Test::RecordProperty("g2_abs", std::to_string(line.max.g2_abs));
    } else {
      EXPECT_LT(line.max.g2_abs, 1e-9);  // 2e-13: rounding of the knot insertion
    }
  }
}

std::string error_of(const std::function<void()>& check) {
  try {
    check();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(ContinuitySource, AdjacencyBeyondTheSourceIsTheSameInputError) {
  PatchSet set = test::build_corpus_coons("generated/cube.obj").patches;
  set.adjacency.push_back(
      {{PatchId(0), PatchSide::kSouth}, {PatchId(set.patches.size()), PatchSide::kNorth}});
  const CountingSource source(set);
  const std::string from_set = error_of([&] { check_continuity(set); });
  EXPECT_NE(from_set.find("names patch " + std::to_string(set.patches.size())), std::string::npos)
      << from_set;
  EXPECT_EQ(error_of([&] { check_continuity(source); }), from_set);
  EXPECT_EQ(source.made(), 0);  // refused before a patch is made
}

TEST(ContinuitySource, PatchWithoutControlPointsIsTheSameInputError) {
  PatchSet set = test::build_corpus_coons("generated/cube.obj").patches;
  set.patches[3].surface = BSplineSurface();
  const CountingSource source(set);
  const std::string from_set = error_of([&] { check_continuity(set); });
  EXPECT_EQ(from_set, "patch 3 has no control points");
  EXPECT_EQ(error_of([&] { check_continuity(source); }), from_set);
}

// A control point at 1e300 made the diagonal D inf and the report's figures meaningless (G0 0,
// -nan at a vertex) with no error; beyond 1e150 squared distances overflow.
TEST(ContinuitySource, ControlPointBeyond1e150IsAnInputError) {
  PatchSet set = test::build_corpus_coons("generated/cube.obj").patches;
  const BSplineSurface& s = set.patches[2].surface;
  std::vector<Eigen::Vector3d> points = s.control_points();
  points[5].y() = 1e300;
  set.patches[2].surface = BSplineSurface(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(),
                                          s.count_u(), s.count_v(), points);
  const std::string from_set = error_of([&] { check_continuity(set); });
  EXPECT_NE(from_set.find("patch 2: control point 5 (counted from 0) is not finite or larger in "
                          "magnitude than 1e150"),
            std::string::npos)
      << from_set;
  EXPECT_EQ(error_of([&] { check_continuity(CountingSource(set)); }), from_set);
}

// A source that cannot make some patches (a failing read, say): the error is the one a loop
// over the patches in order would meet first, for any thread count.
class FailingSource final : public PatchSource {
 public:
  FailingSource(const PatchSet& set, std::vector<std::size_t> failing)
      : set_(set), failing_(std::move(failing)) {}

  const std::string& method() const override { return set_.method; }
  std::size_t size() const override { return set_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return set_.adjacency; }
  Patch patch(PatchId id) const override {
    if (std::find(failing_.begin(), failing_.end(), id.index()) != failing_.end())
      throw InputError("patch " + std::to_string(id.index()) + " cannot be made");
    return set_.patches[id.index()];
  }

 private:
  const PatchSet& set_;
  std::vector<std::size_t> failing_;
};

TEST(ContinuitySource, AFailingSourceGivesTheLowestFailingPatchOnAnyThreadCount) {
  // On two threads oneTBB hands the upper half of the ids to the second one, which can meet 161
  // before the first meets 159 (tbb::parallel_for alone gave 161 in 1 of these 5 runs).
  PatchSet set = test::build_corpus_coons("generated/torus_20x16.obj").patches;
  ASSERT_EQ(set.patches.size(), 320u);
  set.patches[250].surface = BSplineSurface();  // after the failing ones: not the first error
  const FailingSource source(set, {200, 159, 170, 319, 161});
  for (const int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    for (int run = 0; run < 5; ++run) {
      EXPECT_EQ(error_of([&] { check_continuity(source); }), "patch 159 cannot be made")
          << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace meshspline
