#include "hexmesh/hex_boundary.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <string>

#include "meshspline/error.hpp"

namespace meshspline::hexmesh {

std::array<int, 4> hex_face_corners(int face) {
  const int d = face / 2;
  const int a = face % 2;
  const int e1 = d == 0 ? 1 : 0;
  const int e2 = d == 2 ? 1 : 2;
  const auto corner = [&](int s, int t) { return (a << d) | (s << e1) | (t << e2); };
  return {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
}

namespace {

// The face's (s, t) order turns around e_e1 x e_e2, which points out of the cube on the
// sides x = 1, y = 0 and z = 1.
bool st_order_is_outward(int face) {
  return face % 2 != (face / 2) % 2;
}

std::array<int, 4> face_nodes(const HexMesh& mesh, const HexFace& face) {
  std::array<int, 4> nodes{};
  const std::array<int, 4> corners = hex_face_corners(face.face);
  for (int k = 0; k < 4; ++k) {
    nodes[static_cast<std::size_t>(k)] =
        mesh.hexes[face.hex]
                  [static_cast<std::size_t>(kHexCorner[corners[static_cast<std::size_t>(k)]])];
  }
  if (!st_order_is_outward(face.face)) std::swap(nodes[1], nodes[3]);
  return nodes;
}

std::string describe_nodes(std::array<int, 4> nodes) {
  std::ostringstream text;
  text << nodes[0] << ' ' << nodes[1] << ' ' << nodes[2] << ' ' << nodes[3];
  return text.str();
}

}  // namespace

HexBoundary extract_boundary(const HexMesh& mesh) {
  std::map<std::array<int, 4>, std::vector<HexFace>> uses;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    for (int f = 0; f < 6; ++f) {
      std::array<int, 4> key = face_nodes(mesh, {h, f});
      std::sort(key.begin(), key.end());
      uses[key].push_back({h, f});
    }
  }
  PolygonSoup soup;
  soup.source = mesh.source;
  soup.positions = mesh.nodes;
  std::vector<HexFace> source;
  for (const auto& [key, faces] : uses) {
    if (faces.size() > 2) {
      throw InputError(mesh.source.string() + ": the face with nodes " + describe_nodes(key) +
                       " belongs to " + std::to_string(faces.size()) + " hexahedra");
    }
    if (faces.size() == 2) continue;
    std::vector<VertexId> quad;
    for (int n : face_nodes(mesh, faces.front())) quad.emplace_back(n);
    soup.faces.push_back(quad);
    source.push_back(faces.front());
  }
  HexBoundary boundary{PolyMesh(soup), std::move(source), std::vector<int>(mesh.nodes.size(), -1)};
  if (!boundary.surface.is_closed()) {
    throw InputError(mesh.source.string() +
                     ": the boundary faces do not close up (a non-conforming hex mesh: a face "
                     "of one hex only partly shared with another)");
  }
  for (std::size_t v = 0; v < boundary.surface.num_vertices(); ++v) {
    boundary.surface_vertex[boundary.surface.source_vertex(VertexId(v)).index()] =
        static_cast<int>(v);
  }
  return boundary;
}

}  // namespace meshspline::hexmesh
