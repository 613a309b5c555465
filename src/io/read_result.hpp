#pragma once
// Reads a result file back into a PatchSet, choosing the reader from the extension:
// .msp / .mspb (native, exact, with adjacency) or .step/.stp/.igs/.iges (the B-spline faces as
// stored in the CAD file, adjacency left empty).
#include <filesystem>

#include "meshspline/patch_set.hpp"

namespace meshspline::io {

// Throws InputError for an unreadable file, unknown extension or invalid content.
PatchSet read_result(const std::filesystem::path& path);

}  // namespace meshspline::io
