// A hexahedral mesh (".msh" or ".vtk", MESHSPLINE_FUZZ_EXTENSION) as `hex` reads it, through
// the Gmsh API.
#include "fuzz/fuzz_support.hpp"
#include "hexmesh/gmsh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace meshspline;
  const auto path = fuzz::input_file({data, size}, MESHSPLINE_FUZZ_EXTENSION);
  fuzz::refusals_allowed([&] { hexmesh::read_hex_mesh(path); });
  return 0;
}
