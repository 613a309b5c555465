// A mesh file of the format MESHSPLINE_FUZZ_EXTENSION names (".obj", ".off", ".ply", ".stl"),
// read as `info` and `build` read it: the soup, the mesh report, the halfedge mesh.
#include "fuzz/fuzz_support.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_report.hpp"
#include "meshspline/mesh_soup.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace meshspline;
  const auto path = fuzz::input_file({data, size}, MESHSPLINE_FUZZ_EXTENSION);
  fuzz::refusals_allowed([&] {
    const PolygonSoup soup = read_polygon_soup(path);
    for (const Eigen::Vector3d& p : soup.positions)
      fuzz::expect(p.allFinite(), "a vertex is not finite");
    const MeshReport report = validate(soup);
    fuzz::expect(report.diagonal >= 0, "the diagonal is negative or NaN");
    const PolyMesh mesh(soup);
    fuzz::expect(mesh.num_faces() == soup.faces.size(), "the halfedge mesh lost faces");
  });
  return 0;
}
