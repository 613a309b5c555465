// Batched evaluation (surface_samples.hpp) against the point evaluator of each patch, on a G2
// build of a real mesh: the same values, the same bits on one and two threads, each patch of a
// list visited once, and errors that name the sample.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <Eigen/Geometry>

#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "meshspline/error.hpp"
#include "meshspline/surface_samples.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

using Eigen::Vector3d;

const PatchSet& torus_patches() {
  static const PatchSet set = test::build_corpus_coons("real/catmark_torus.obj").patches;
  return set;
}

double shortest_span(const std::vector<double>& knots) {
  double shortest = INFINITY;
  for (std::size_t i = 1; i < knots.size(); ++i) {
    if (knots[i] > knots[i - 1]) shortest = std::min(shortest, knots[i] - knots[i - 1]);
  }
  return shortest;
}

// A source that counts the patches it hands out.
class CountingSource final : public PatchSource {
 public:
  explicit CountingSource(const PatchSet& set) : set_(set) {}
  const std::string& method() const override { return set_.method; }
  std::size_t size() const override { return set_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return set_.adjacency; }
  Patch patch(PatchId id) const override {
    ++made_;
    return set_.patches[id.index()];
  }
  std::size_t made() const { return made_; }

 private:
  const PatchSet& set_;
  mutable std::atomic<std::size_t> made_{0};
};

TEST(SurfaceSamples, GridIsThePointEvaluatorOnEveryPatch) {
  const PatchSet& set = torus_patches();
  const PatchSetSource source(set);
  const std::vector<double> grid_u{0.0, 0.1, 0.35, 0.5, 0.9, 1.0}, grid_v{0.0, 0.25, 0.7, 1.0};
  const SurfaceSamples s = sample_grid(source, grid_u, grid_v, 2);
  ASSERT_EQ(s.size(), set.patches.size() * grid_u.size() * grid_v.size());
  // The same sums in another order differ by rounding: at most about eps times the number of
  // terms, (p_u + 1)(p_v + 1), times their size, which for a partial of order r is bounded by
  // max |P| (p / h)^r (Markov's inequality on each knot span of length h; degree 11, h = 1/3).
  const std::array<int, 7> order{0, 1, 1, 2, 2, 2, 1};
  double worst = 0.0;
  for (std::size_t p = 0; p < set.patches.size(); ++p) {
    const BSplineSurface& surface = set.patches[p].surface;
    double net = 0.0;
    for (const Vector3d& c : surface.control_points()) net = std::max(net, c.norm());
    const double markov = std::max(surface.degree_u() / shortest_span(surface.knots_u()),
                                   surface.degree_v() / shortest_span(surface.knots_v()));
    const double terms = (surface.degree_u() + 1) * (surface.degree_v() + 1);
    for (std::size_t i = 0; i < grid_u.size(); ++i) {
      for (std::size_t j = 0; j < grid_v.size(); ++j) {
        const double u = surface.u_start() + grid_u[i] * (surface.u_end() - surface.u_start());
        const double v = surface.v_start() + grid_v[j] * (surface.v_end() - surface.v_start());
        const SurfacePartials d = surface.derivatives(u, v, 2, 2);
        const std::size_t m = (p * grid_u.size() + i) * grid_v.size() + j;
        const Vector3d normal = d(1, 0).cross(d(0, 1)).normalized();
        const std::array<std::pair<Vector3d, Vector3d>, 7> pairs{{{s.point[m], d(0, 0)},
                                                                  {s.su[m], d(1, 0)},
                                                                  {s.sv[m], d(0, 1)},
                                                                  {s.suu[m], d(2, 0)},
                                                                  {s.suv[m], d(1, 1)},
                                                                  {s.svv[m], d(0, 2)},
                                                                  {s.normal[m], normal}}};
        for (std::size_t k = 0; k < pairs.size(); ++k) {
          // The normal's gap is that of S_u x S_v over its length.
          const double size = k == 6 ? net * markov / d(1, 0).cross(d(0, 1)).norm() * net * markov
                                     : net * std::pow(markov, order[k]);
          const double rounding = terms * std::numeric_limits<double>::epsilon() * size;
          worst = std::max(worst, (pairs[k].first - pairs[k].second).norm() / rounding);
        }
      }
    }
  }
  EXPECT_LT(worst, 1.0);
}

// Moved 1e6 from the origin, the partials keep their digits (the grid contracts the control
// points relative to one of them, as the point evaluator does): without that, S_u differed from
// the point evaluator's by 1e-9.
TEST(SurfaceSamples, FarFromTheOriginThePartialsKeepTheirDigits) {
  PatchSet far = torus_patches();
  const Vector3d offset(1e6, -2e6, 3e5);
  for (Patch& patch : far.patches) {
    const BSplineSurface& s = patch.surface;
    std::vector<Vector3d> points = s.control_points();
    for (Vector3d& p : points) p += offset;
    patch.surface = BSplineSurface(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(),
                                   s.count_u(), s.count_v(), std::move(points));
  }
  const SurfaceSamples s = sample_grid(PatchSetSource(far), 5, 2);
  double worst = 0, size = 0;
  for (std::size_t p = 0; p < far.patches.size(); ++p) {
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        const SurfacePartials d = far.patches[p].surface.derivatives(i / 4.0, j / 4.0, 2, 2);
        const std::size_t m = (p * 5 + i) * 5 + j;
        for (const auto& [got, want] : {std::pair{s.su[m], d(1, 0)}, std::pair{s.sv[m], d(0, 1)},
                                        std::pair{s.suv[m], d(1, 1)}}) {
          worst = std::max(worst, (got - want).norm());
          size = std::max(size, want.norm());
        }
      }
    }
  }
  EXPECT_LT(worst, 1e-12 * size);
}

TEST(SurfaceSamples, OnlyWhatIsAskedFor) {
  const PatchSetSource source(torus_patches());
  const SurfaceSamples positions = sample_grid(source, 4, 0);
  EXPECT_EQ(positions.point.size(), torus_patches().patches.size() * 16);
  EXPECT_TRUE(positions.su.empty());
  EXPECT_TRUE(positions.normal.empty());
  const SurfaceSamples first = sample_grid(source, 4, 1);
  EXPECT_EQ(first.normal.size(), first.size());
  EXPECT_TRUE(first.suu.empty());
  EXPECT_EQ(0, std::memcmp(first.point.data(), positions.point.data(),
                           positions.size() * sizeof(Vector3d)));
}

TEST(SurfaceSamples, TheSameBitsOnOneAndTwoThreads) {
  const PatchSetSource source(torus_patches());
  const auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return sample_grid(source, 9, 2);
  };
  const SurfaceSamples one = run(1), two = run(2);
  for (const auto& [a, b] : {std::pair{&one.point, &two.point},
                             {&one.su, &two.su},
                             {&one.normal, &two.normal},
                             {&one.svv, &two.svv}}) {
    ASSERT_EQ(a->size(), b->size());
    EXPECT_EQ(0, std::memcmp(a->data(), b->data(), a->size() * sizeof(Vector3d)));
  }
}

TEST(SurfaceSamples, ListVisitsEachPatchOnceAndKeepsTheOrder) {
  const PatchSet& set = torus_patches();
  const CountingSource source(set);
  std::mt19937 random(7);
  std::vector<PatchId> ids;
  std::vector<double> u, v;
  for (int m = 0; m < 500; ++m) {
    const std::size_t p = random() % 10;  // 50 samples per patch, shuffled
    const BSplineSurface& s = set.patches[p].surface;
    ids.emplace_back(p);
    u.push_back(std::uniform_real_distribution<double>(s.u_start(), s.u_end())(random));
    v.push_back(std::uniform_real_distribution<double>(s.v_start(), s.v_end())(random));
  }
  const SurfaceSamples s = evaluate_many(source, ids, u, v, 1);
  EXPECT_EQ(source.made(), 10u);
  for (std::size_t m = 0; m < ids.size(); ++m) {
    const SurfacePartials d = set.patches[ids[m].index()].surface.derivatives(u[m], v[m], 1, 1);
    EXPECT_EQ(s.point[m], d(0, 0)) << m;
    EXPECT_EQ(s.su[m], d(1, 0)) << m;
    EXPECT_EQ(s.sv[m], d(0, 1)) << m;
  }
}

void expect_refused(const std::function<void()>& call, const std::string& words) {
  try {
    call();
    ADD_FAILURE() << "not refused: " << words;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(SurfaceSamples, ErrorsNameTheSample) {
  const PatchSetSource source(torus_patches());
  const std::vector<double> grid{0.0, 1.5};
  expect_refused([&] { sample_grid(source, 3, 3); }, "derivatives must be 0, 1 or 2, not 3");
  expect_refused([&] { sample_grid(source, 1, 0); }, "k >= 2");
  expect_refused([&] { sample_grid(source, grid, grid, 0); }, "grid_u[1] is 1.5");
  const std::vector<PatchId> ids{PatchId(0), PatchId(32)};
  const std::vector<double> u{0.5, 0.5}, v{0.5, 0.5};
  expect_refused([&] { evaluate_many(source, ids, u, v, 0); },
                 "sample 1: patch 32 does not exist (32 patches)");
  const std::vector<PatchId> first{PatchId(0), PatchId(0)};
  const std::vector<double> outside{0.5, 2.0};
  expect_refused([&] { evaluate_many(source, first, u, outside, 0); },
                 "sample 1: (0.5, 2) is outside the domain");
  expect_refused([&] { evaluate_many(source, first, u, std::vector<double>{0.5}, 0); },
                 "2 patch ids, 2 u and 1 v values");
}

}  // namespace
}  // namespace meshspline
