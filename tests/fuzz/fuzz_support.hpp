#pragma once
// Shared by the libFuzzer harnesses (tests/fuzz/fuzz_*.cpp): each defines
// LLVMFuzzerTestOneInput, built with -fsanitize=fuzzer by scripts/fuzz or with replay_main.cpp
// into a ctest that runs the seeds and every input that ever failed.
//
// The oracle: an input may be refused with meshspline::InputError; any other exception escapes
// (std::terminate: a finding), as does a violated expectation (`expect`), a crash, a hang or a
// sanitizer report.
#include <unistd.h>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>

#include "meshspline/error.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::fuzz {

// The input as a file with the given extension (".obj"), in a folder of this process, rewritten
// for every input: the readers take paths.
inline std::filesystem::path input_file(std::span<const std::uint8_t> data,
                                        std::string_view extension) {
  static const std::filesystem::path folder = [] {
    std::filesystem::path f =
        std::filesystem::temp_directory_path() / ("meshspline-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(f);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(folder, ignored);
    });
    return f;
  }();
  const std::filesystem::path path = folder / ("input" + std::string(extension));
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  return path;
}

// Runs f; an InputError is a refusal, which is fine.
template <class F>
void refusals_allowed(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

// Aborts (a finding) with the message unless the condition holds.
inline void expect(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "meshspline fuzz: expectation failed: %s\n", what);
  std::abort();
}

// Every control point and knot finite: what a reader or builder returns must be usable.
inline void expect_finite(const PatchSet& patches) {
  for (const Patch& patch : patches.patches) {
    for (const Eigen::Vector3d& p : patch.surface.control_points())
      expect(p.allFinite(), "a control point is not finite");
    for (const std::vector<double>* knots : {&patch.surface.knots_u(), &patch.surface.knots_v()})
      for (const double k : *knots) expect(std::isfinite(k), "a knot is not finite");
  }
}

}  // namespace meshspline::fuzz
