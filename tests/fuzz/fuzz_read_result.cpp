// A result file of the format MESHSPLINE_FUZZ_EXTENSION names (".msp", ".mspb", ".step",
// ".iges"), read as `check` reads it and, when small, checked.
#include "fuzz/fuzz_support.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/result_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace meshspline;
  const auto path = fuzz::input_file({data, size}, MESHSPLINE_FUZZ_EXTENSION);
  fuzz::refusals_allowed([&] {
    const PatchSet patches = read_result(path);
    fuzz::expect_finite(patches);
    if (patches.patches.size() <= 16) {
      ContinuityOptions options;
      options.samples = 5;
      check_continuity(patches, options);
    }
  });
  return 0;
}
