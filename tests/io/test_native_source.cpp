// The native writers fed by a PatchSource that makes each patch when asked (as the Coons source
// does), encoding patches on several threads: the bytes equal those written from the PatchSet
// and the .msp equals the whole document dumped at once, for one and for two threads; every
// patch is asked for once; a failing patch reports the lowest failing index and leaves the
// previous file in place.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <utility>

#include "analysis/parallel_patch_check.hpp"
#include "io/native_format.hpp"
#include "io/native_schema.hpp"
#include "io/patch_fixtures.hpp"
#include "io/write_result.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {
namespace {

namespace fs = std::filesystem;

// Patch i: face i % 6 of pillowed_cube(degree, bulge), moved by 3 (i / 6) along x: a row of
// cubes. Made anew on every call (which it records); the calls for the ids in `failing` throw.
Patch cube_row_patch(std::size_t i, int degree, double bulge) {
  Patch patch = testing::pillowed_cube(degree, bulge).patches[i % 6];
  std::vector<Eigen::Vector3d> points = patch.surface.control_points();
  for (Eigen::Vector3d& p : points) p.x() += 3.0 * static_cast<double>(i / 6);
  const BSplineSurface& s = patch.surface;
  patch.surface = BSplineSurface(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(), s.count_u(),
                                 s.count_v(), std::move(points));
  patch.face = FaceId(i);
  return patch;
}

PatchSet cube_row(std::size_t cubes, int degree, double bulge) {
  PatchSet set;
  set.method = "test-cube-row";
  for (std::size_t i = 0; i < 6 * cubes; ++i)
    set.patches.push_back(cube_row_patch(i, degree, bulge));
  set.adjacency = testing::adjacency_by_corners(set.patches);
  return set;
}

class MadeOnDemand final : public PatchSource {
 public:
  MadeOnDemand(std::size_t cubes, int degree, double bulge)
      : degree_(degree), bulge_(bulge), set_(cube_row(cubes, degree, bulge)) {}

  const std::string& method() const override { return set_.method; }
  std::size_t size() const override { return set_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return set_.adjacency; }
  Patch patch(PatchId id) const override {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      asked_.push_back(id.index());
    }
    if (failing.count(id.index()))
      throw InputError("patch " + std::to_string(id.index()) + " cannot be made");
    return cube_row_patch(id.index(), degree_, bulge_);
  }

  const PatchSet& held() const { return set_; }
  std::vector<std::size_t> asked_sorted() const {
    std::vector<std::size_t> asked = asked_;
    std::sort(asked.begin(), asked.end());
    return asked;
  }
  void forget_asked() { asked_.clear(); }

  std::set<std::size_t> failing;

 private:
  int degree_;
  double bulge_;
  PatchSet set_;
  mutable std::mutex mutex_;
  mutable std::vector<std::size_t> asked_;
};

// The patches of a cube row, each checked in parallel (ParallelPatchCheck) before it is handed
// out.
class ParallelMaking final : public PatchSource {
 public:
  explicit ParallelMaking(std::size_t cubes) : set_(cube_row(cubes, 4, 0.3)) {}

  const std::string& method() const override { return set_.method; }
  std::size_t size() const override { return set_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return set_.adjacency; }
  Patch patch(PatchId id) const override {
    Patch made = set_.patches[id.index()];
    check_(made.surface, id.index());
    return made;
  }

  const PatchSet& held() const { return set_; }
  int begun_while_making() const { return check_.begun_inside_another(); }

 private:
  PatchSet set_;
  meshspline::testing::ParallelPatchCheck check_{24};
};

std::string bytes_of(const std::function<void(std::ostream&)>& write) {
  std::stringstream stream;
  write(stream);
  return stream.str();
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(NativeSource, BytesEqualThoseOfThePatchSetAndOfTheWholeDocumentOnAnyThreadCount) {
  const MadeOnDemand source(20, 4, 0.3);
  const PatchSet& set = source.held();
  ASSERT_EQ(set.adjacency.size(), 20u * 12u);  // 12 edges per cube

  // The document built whole and dumped at once.
  NativeJson whole = native_header(set.method, "c.obj");
  whole["patches"] = NativeJson::array();
  for (std::size_t i = 0; i < set.patches.size(); ++i)
    whole["patches"].push_back(patch_to_json(set.patches[i], i));
  whole["adjacency"] = NativeJson::array();
  for (const PatchAdjacency& a : set.adjacency) whole["adjacency"].push_back(adjacency_to_json(a));

  const std::string held_binary =
      bytes_of([&](std::ostream& out) { write_native_binary(out, set, "c.obj"); });
  for (const std::size_t threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const std::string text =
        bytes_of([&](std::ostream& out) { write_native(out, source, "c.obj"); });
    EXPECT_EQ(text, whole.dump() + "\n") << threads << " threads";
    EXPECT_EQ(text, bytes_of([&](std::ostream& out) { write_native(out, set, "c.obj"); }))
        << threads << " threads";
    EXPECT_EQ(bytes_of([&](std::ostream& out) { write_native_binary(out, source, "c.obj"); }),
              held_binary)
        << threads << " threads";
  }
}

// A thread waiting in the source's own parallel_for takes no other patch to encode, so each
// thread holds one patch at a time whatever the source does. Without isolation threads took
// others on 16 threads (this test then failed in 2 to 5 of 6 runs, fewer on a loaded machine);
// on 2 oneTBB does not hand them other work.
TEST(NativeSource, ASourceRunningOneTbbWorkHasOnePatchPerThread) {
  const ParallelMaking source(100);
  const std::string held =
      bytes_of([&](std::ostream& out) { write_native_binary(out, source.held(), "c.obj"); });
  for (const auto& [threads, runs] : {std::pair{2, 1}, std::pair{16, 12}}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    tbb::task_arena arena(threads);
    for (int run = 0; run < meshspline::testing::schedule_runs(runs); ++run) {
      SCOPED_TRACE(std::to_string(threads) + " threads, run " + std::to_string(run));
      const ParallelMaking counted(100);
      arena.execute([&] {
        EXPECT_EQ(bytes_of([&](std::ostream& out) { write_native_binary(out, counted, "c.obj"); }),
                  held);
      });
      EXPECT_EQ(counted.begun_while_making(), 0);
    }
  }
}

TEST(NativeSource, EachPatchIsAskedForOnce) {
  MadeOnDemand source(10, 3, 0.2);
  std::vector<std::size_t> each_once(source.size());
  for (std::size_t i = 0; i < each_once.size(); ++i) each_once[i] = i;
  bytes_of([&](std::ostream& out) { write_native(out, source, "c.obj"); });
  EXPECT_EQ(source.asked_sorted(), each_once);
  source.forget_asked();
  bytes_of([&](std::ostream& out) { write_native_binary(out, source, "c.obj"); });
  EXPECT_EQ(source.asked_sorted(), each_once);
}

TEST(NativeSource, FilesEqualWriteResultsAndAFailureKeepsTheOldFile) {
  const fs::path folder = fs::temp_directory_path() / "meshspline-native-source";
  fs::remove_all(folder);
  fs::create_directories(folder);
  for (const char* name : {"a.msp", "a.mspb"}) {
    const fs::path streamed = folder / name, held = folder / ("held_" + std::string(name));
    MadeOnDemand source(10, 3, 0.4);
    write_native_result(source, streamed, {"cube.obj", {}, false});
    write_result(source.held(), held, {"cube.obj", {}, false});
    const std::string bytes = file_bytes(streamed);
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_EQ(bytes, file_bytes(held)) << name;

    // Several threads encode at once; the error is the lowest failing patch's.
    source.failing = {57, 31, 44};
    try {
      write_native_result(source, streamed, {"other.obj", {}, false});
      ADD_FAILURE() << "no error for " << name;
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "patch 31 cannot be made") << name;
    }
    EXPECT_EQ(file_bytes(streamed), bytes) << name;
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++entries;
  EXPECT_EQ(entries, 4u);  // no temporary left behind

  const MadeOnDemand source(1, 3, 0.4);
  try {
    write_native_result(source, folder / "a.step", {"cube.obj", {}, false});
    ADD_FAILURE() << "no error for .step";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("only .msp and .mspb are written one patch at a time; for '.step'"),
              std::string::npos)
        << message;
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace meshspline::io
