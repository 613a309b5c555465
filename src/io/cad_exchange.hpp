#pragma once
// STEP (AP214) and IGES (5.3) exchange through OpenCASCADE. Every patch becomes one face on
// an exact Geom_BSplineSurface (same degrees, knots, multiplicities and poles: nothing is
// approximated); the faces are sewn into a shell, and a closed shell is made a solid.
#include <filesystem>
#include <string>

#include "meshspline/patch_set.hpp"

namespace meshspline::io {

// What the file header records. Coordinates are written as they are, declared in
// millimetres (the methods keep the input mesh's units; say mm = input unit).
struct CadHeader {
  std::string product_name = "meshspline result";
  std::string source;  // input file name
};

// Sewing joins face boundaries closer than this fraction of the bounding-box diagonal.
inline constexpr double kSewingTolerance = 1e-7;

// Both write to a temporary file beside `path` and rename it; on any failure nothing is left
// behind and InputError is thrown (e.g. a patch OpenCASCADE refuses, an unwritable folder).
void write_step(const PatchSet& patch_set, const std::filesystem::path& path,
                const CadHeader& header);
void write_iges(const PatchSet& patch_set, const std::filesystem::path& path,
                const CadHeader& header);

// Reads every face of a .step/.stp/.igs/.iges file as a non-rational B-spline patch (the
// whole surface, trimming ignored), u reversed on reversed faces so that S_u x S_v points
// the way the face's normal does. Adjacency is left empty. Throws InputError for
// unreadable files and rational or non-B-spline-convertible faces.
PatchSet read_cad(const std::filesystem::path& path);

}  // namespace meshspline::io
