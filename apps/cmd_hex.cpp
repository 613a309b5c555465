// meshspline hex INPUT.{msh,vtk} -o OUTPUT.{msh,vtk,vtu} [--order 2] [--normals estimated|sphere]
// [--center X Y Z]: seed 001 Sec. 3.3, a linear hex mesh curved to the G1 biquartic surface
// through its boundary (docs/hexmesh.md), written as Lagrange hexahedra of the given order.
// Refused, naming the element and point, when the curved map's Jacobian determinant is not
// positive at some node or Gauss point.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "base/atomic_file.hpp"
#include "base/stopwatch.hpp"
#include "commands.hpp"
#include "hexmesh/curved_hex_mesh.hpp"
#include "hexmesh/gmsh_io.hpp"
#include "hexmesh/jacobian_quality.hpp"
#include "hexmesh/lagrange_sampling.hpp"
#include "hexmesh/vtk_lagrange.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"

namespace meshspline::cli {
namespace {

struct HexOptions {
  std::string input;
  std::string output;
  int order = 2;
  std::string normals = "estimated";
  std::vector<double> center = {0, 0, 0};
};

std::string describe_sample(const hexmesh::HexMesh& mesh, const hexmesh::JacobianSample& s) {
  std::ostringstream text;
  text << hexmesh::describe_hex(mesh, s.element) << " at "
       << (s.gauss_point ? "Gauss point" : "node") << " (" << s.reference.x() << ", "
       << s.reference.y() << ", " << s.reference.z() << "): det J " << s.determinant
       << ", scaled Jacobian " << s.scaled;
  return text.str();
}

void run_hex(const HexOptions& o) {
  const std::filesystem::path output(o.output);
  if (output.extension() != ".msh" && output.extension() != ".vtk" &&
      output.extension() != ".vtu") {
    throw InputError(o.output + ": output must be .msh, .vtk or .vtu");
  }
  base::require_output_folder(output);
  base::require_output_is_not_input(output, o.input);
  base::Stopwatch watch;
  const hexmesh::HexMesh mesh = hexmesh::read_hex_mesh(o.input);
  hexmesh::require_positive_corners(mesh);
  hexmesh::HexBoundary boundary = hexmesh::extract_boundary(mesh);
  std::cout << o.input << ": " << mesh.nodes.size() << " nodes, " << mesh.hexes.size()
            << " hexahedra, " << boundary.surface.num_faces() << " boundary quads (" << std::fixed
            << std::setprecision(1) << 1e3 * watch.seconds() << " ms)\n";

  watch.restart();
  const std::vector<Eigen::Vector3d> normals =
      o.normals == "sphere"
          ? hexmesh::radial_normals(boundary.surface, {o.center[0], o.center[1], o.center[2]})
          : estimated_vertex_normals(boundary.surface);
  const hexmesh::CurvedHexMesh curved = hexmesh::curve_hex_mesh(mesh, std::move(boundary), normals);
  const double surface_ms = 1e3 * watch.seconds();
  const ContinuityMaxima g1 = check_continuity(curved.surface.patches).maxima;
  std::cout << "boundary: " << curved.surface.patches.patches.size() << " biquartic patches ("
            << o.normals << " normals), G1 conditions residual " << std::scientific
            << std::setprecision(2) << curved.surface.max_g1_residual << ", measured G1 angle "
            << g1.g1.value << " rad on sides, " << g1.vertex_g1.value << " rad at vertices ("
            << std::fixed << std::setprecision(1) << surface_ms << " ms)\n";

  watch.restart();
  const hexmesh::JacobianReport jacobians = hexmesh::check_jacobians(curved.elements, o.order);
  std::cout << "Jacobian: " << jacobians.samples << " samples (order " << o.order
            << " nodes and Gauss points), min scaled Jacobian " << std::setprecision(4)
            << jacobians.worst.scaled << " (" << describe_sample(mesh, jacobians.worst) << "; "
            << std::setprecision(1) << 1e3 * watch.seconds() << " ms)\n";
  std::cout << "  straight-sided mesh: min scaled Jacobian " << std::setprecision(4)
            << hexmesh::check_jacobians(hexmesh::straight_hexes(mesh), o.order).worst.scaled
            << '\n';
  if (!jacobians.nonpositive.empty()) {
    throw InputError(std::to_string(jacobians.nonpositive.size()) +
                     " samples with a non-positive Jacobian determinant, first " +
                     describe_sample(mesh, jacobians.nonpositive.front()) + "; nothing written");
  }

  watch.restart();
  const hexmesh::LagrangeHexMesh lagrange =
      hexmesh::sample_lagrange(mesh, curved.elements, o.order);
  const hexmesh::JacobianReport written = hexmesh::check_jacobians(lagrange);
  std::cout << "  written Lagrange elements: min scaled Jacobian " << std::setprecision(4)
            << written.worst.scaled << '\n';
  if (!written.nonpositive.empty()) {
    throw InputError("the order-" + std::to_string(o.order) + " Lagrange elements fold: " +
                     describe_sample(mesh, written.nonpositive.front()) + "; nothing written");
  }
  if (output.extension() == ".msh") {
    hexmesh::write_gmsh_hex(output, lagrange);
  } else {
    hexmesh::write_vtk_lagrange_hex(output, lagrange);
  }
  std::cout << "wrote " << o.output << ": " << lagrange.elements.size() << " hexahedra of order "
            << o.order << ", " << lagrange.nodes.size() << " nodes (" << std::setprecision(1)
            << 1e3 * watch.seconds() << " ms)\n";
}

}  // namespace

void add_hex_command(CLI::App& app) {
  auto options = std::make_shared<HexOptions>();
  CLI::App* cmd = app.add_subcommand("hex",
                                     "Curve a hexahedral mesh to the G1 biquartic surface of its "
                                     "boundary (Xue, Demkowicz and Rachowicz Sec. 3.3)");
  cmd->add_option("input", options->input, "Hex mesh: Gmsh .msh or legacy VTK .vtk")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", options->output, "Lagrange hex mesh: .msh, .vtk or .vtu")
      ->required();
  cmd->add_option("--order", options->order, "Lagrange order of the output elements")
      ->check(CLI::Range(1, 4));
  cmd->add_option("--normals", options->normals,
                  "Boundary normals: estimated from the boundary quads, or of a sphere")
      ->check(CLI::IsMember({"estimated", "sphere"}));
  cmd->add_option("--center", options->center, "Centre of the sphere for --normals sphere")
      ->expected(3);
  cmd->callback([options, cmd] {
    if (cmd->count("--center") > 0 && options->normals != "sphere")
      throw InputError("--center is the centre of --normals sphere; it needs --normals sphere");
    run_hex(*options);
  });
}

}  // namespace meshspline::cli
