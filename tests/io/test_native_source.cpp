// The native writers fed by a PatchSource that makes each patch when asked (as the Coons source
// does): the bytes equal those written from the PatchSet, the .msp equals the whole document
// dumped at once, the patches are asked for one at a time in order, and a source that fails
// midway leaves the previous file in place.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/native_format.hpp"
#include "io/native_schema.hpp"
#include "io/patch_fixtures.hpp"
#include "io/write_result.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {
namespace {

namespace fs = std::filesystem;

// Makes patch i by pillowed_cube(degree, bulge) anew on every call and records the order of the
// calls; `fail_at` makes that call throw.
class MadeOnDemand final : public PatchSource {
 public:
  MadeOnDemand(int degree, double bulge)
      : degree_(degree), bulge_(bulge), set_(testing::pillowed_cube(degree, bulge)) {}

  const std::string& method() const override { return set_.method; }
  std::size_t size() const override { return set_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return set_.adjacency; }
  Patch patch(PatchId id) const override {
    asked.push_back(id.index());
    if (id.index() == fail_at)
      throw InputError("patch " + std::to_string(fail_at) + " cannot be made");
    return testing::pillowed_cube(degree_, bulge_).patches[id.index()];
  }

  mutable std::vector<std::size_t> asked;
  std::size_t fail_at = std::size_t(-1);

 private:
  int degree_;
  double bulge_;
  PatchSet set_;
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

TEST(NativeSource, BytesEqualThoseOfThePatchSetAndOfTheWholeDocument) {
  const MadeOnDemand source(4, 0.3);
  const PatchSet set = testing::pillowed_cube(4, 0.3);

  const std::string text = bytes_of([&](std::ostream& out) { write_native(out, source, "c.obj"); });
  EXPECT_EQ(text, bytes_of([&](std::ostream& out) { write_native(out, set, "c.obj"); }));
  // The document built whole and dumped at once.
  NativeJson whole = native_header(set.method, "c.obj");
  whole["patches"] = NativeJson::array();
  for (std::size_t i = 0; i < set.patches.size(); ++i)
    whole["patches"].push_back(patch_to_json(set.patches[i], i));
  whole["adjacency"] = NativeJson::array();
  for (const PatchAdjacency& a : set.adjacency) whole["adjacency"].push_back(adjacency_to_json(a));
  EXPECT_EQ(text, whole.dump() + "\n");

  const std::string binary =
      bytes_of([&](std::ostream& out) { write_native_binary(out, source, "c.obj"); });
  EXPECT_EQ(binary, bytes_of([&](std::ostream& out) { write_native_binary(out, set, "c.obj"); }));
}

TEST(NativeSource, EachPatchIsAskedForOnceInOrder) {
  const std::vector<std::size_t> in_order = {0, 1, 2, 3, 4, 5};
  MadeOnDemand source(3, 0.2);
  bytes_of([&](std::ostream& out) { write_native(out, source, "c.obj"); });
  EXPECT_EQ(source.asked, in_order);
  source.asked.clear();
  bytes_of([&](std::ostream& out) { write_native_binary(out, source, "c.obj"); });
  EXPECT_EQ(source.asked, in_order);
}

TEST(NativeSource, FilesEqualWriteResultsAndAFailureKeepsTheOldFile) {
  const fs::path folder = fs::temp_directory_path() / "meshspline-native-source";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const PatchSet set = testing::pillowed_cube(3, 0.4);
  for (const char* name : {"a.msp", "a.mspb"}) {
    const fs::path streamed = folder / name, held = folder / ("held_" + std::string(name));
    MadeOnDemand source(3, 0.4);
    write_native_result(source, streamed, {"cube.obj", {}, false});
    write_result(set, held, {"cube.obj", {}, false});
    const std::string bytes = file_bytes(streamed);
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_EQ(bytes, file_bytes(held)) << name;

    source.fail_at = 3;
    EXPECT_THROW(write_native_result(source, streamed, {"other.obj", {}, false}), InputError)
        << name;
    EXPECT_EQ(file_bytes(streamed), bytes) << name;
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++entries;
  EXPECT_EQ(entries, 4u);  // no temporary left behind

  const MadeOnDemand source(3, 0.4);
  try {
    write_native_result(source, folder / "a.step", {"cube.obj", {}, false});
    ADD_FAILURE() << "no error for .step";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs .msp or .mspb, not '.step'"), std::string::npos)
        << e.what();
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace meshspline::io
