#include "hexmesh/gmsh_io.hpp"

#include <gmsh.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "base/atomic_file.hpp"
#include "meshspline/error.hpp"

namespace meshspline::hexmesh {
namespace {

// A new folder in the temporary directory, mode 0700 (mkdtemp), removed with what it holds.
struct ScratchFolder {
  std::filesystem::path path;
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "meshspline-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw InputError("cannot make a scratch folder in " +
                       std::filesystem::temp_directory_path().string() + ": " +
                       std::strerror(errno));
    path = pattern;
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

constexpr int kGmshHex8 = 5;

// The Gmsh API keeps global state: one session per call, silent, without the user's
// configuration files.
class GmshSession {
 public:
  GmshSession() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
  }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

// Runs f, turning Gmsh's errors (it throws its message as a std::string) into InputError.
template <class F>
void with_gmsh_errors(const std::filesystem::path& path, F f) {
  try {
    f();
  } catch (const std::string& message) {
    throw InputError(path.string() + ": " + (message.empty() ? "Gmsh cannot read it" : message));
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

struct ElementProperties {
  std::string name;
  int dim = 0;
  int order = 0;
  int num_nodes = 0;
  int num_primary = 0;
  std::vector<double> reference;  // node coordinates on Gmsh's reference element
};

// Inside a session.
ElementProperties element_properties(int type) {
  ElementProperties p;
  gmsh::model::mesh::getElementProperties(type, p.name, p.dim, p.order, p.num_nodes, p.reference,
                                          p.num_primary);
  return p;
}

// Gmsh reads an element that names a node the file does not define without a word, and
// getElements then dereferences the missing node (found by scripts/mutation-fuzz). In an ASCII
// MSH 4 file (what Gmsh and meshspline write) the elements' node tags are checked against the
// nodes' first; other files, and files this reading does not follow, are left to Gmsh.
void require_defined_element_nodes(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  long long number = 0;
  const auto next = [&] {
    ++number;
    return static_cast<bool>(std::getline(in, line));
  };
  const auto counts = [&](std::size_t skip) {  // the number after `skip` fields of the line
    std::istringstream fields(line);
    std::string field;
    for (std::size_t k = 0; k < skip; ++k) fields >> field;
    long long count = -1;
    fields >> count;
    return count;
  };
  if (!next() || line.rfind("$MeshFormat", 0) != 0 || !next()) return;
  double version = 0;
  int file_type = -1;
  std::istringstream(line) >> version >> file_type;
  if (!(version >= 4 && version < 5) || file_type != 0) return;
  std::unordered_set<std::string> nodes;
  while (next()) {
    const bool node_section = line.rfind("$Nodes", 0) == 0;
    if (!node_section && line.rfind("$Elements", 0) != 0) continue;
    if (!next()) return;
    const long long blocks = counts(0);
    for (long long b = 0; b < blocks; ++b) {
      if (!next()) return;
      const long long count = counts(3);  // entityDim entityTag parametric|elementType count
      if (count < 0) return;
      for (long long k = 0; k < count; ++k) {
        if (!next()) return;
        std::istringstream fields(line);
        std::string tag;
        fields >> tag;
        if (node_section) {
          nodes.insert(tag);
          continue;
        }
        for (std::string node; fields >> node;) {
          if (!nodes.contains(node))
            throw InputError(path.string() + ":" + std::to_string(number) + ": element " + tag +
                             " names node " + node + ", which the file does not define");
        }
      }
      if (node_section) {
        for (long long k = 0; k < count; ++k)
          if (!next()) return;  // the coordinates
      }
    }
  }
}

// Gmsh reads a coordinate that overflows (1e3080) as infinity and its VTK reader then crashes
// on it (found by scripts/fuzz). In a text file every number must be finite; binary files are
// left to Gmsh.
void require_finite_numbers(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (long long number = 1; std::getline(in, line); ++number) {
    if (line.find('\0') != std::string::npos) return;  // binary data
    std::istringstream tokens(line);
    for (std::string token; tokens >> token;) {
      char* stop = nullptr;
      const double value = std::strtod(token.c_str(), &stop);  // overflow: infinity
      if (stop == token.c_str() + token.size() && !std::isfinite(value))
        throw InputError(path.string() + ":" + std::to_string(number) + ": the number '" + token +
                         "' is not finite (or too large for a double)");
    }
  }
}

}  // namespace

HexMesh read_hex_mesh(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path.string() + ": no such file");
  }
  HexMesh mesh;
  mesh.source = path;
  const GmshSession session;
  std::vector<std::size_t> node_tags;
  std::vector<double> coords;
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags;
  std::vector<std::vector<std::size_t>> element_nodes;
  require_finite_numbers(path);
  require_defined_element_nodes(path);
  with_gmsh_errors(path, [&] {
    gmsh::open(path.string());
    std::vector<double> parametric;
    gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, false, false);
    gmsh::model::mesh::getElements(types, element_tags, element_nodes);
  });

  std::unordered_map<std::size_t, int> node_index;
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    const Eigen::Vector3d x(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
    if (!x.allFinite()) {
      throw InputError(path.string() + ": node " + std::to_string(node_tags[i]) +
                       " has a coordinate that is not a finite number");
    }
    node_index.emplace(node_tags[i], static_cast<int>(i));
    mesh.nodes.push_back(x);
  }

  for (std::size_t t = 0; t < types.size(); ++t) {
    ElementProperties properties;
    with_gmsh_errors(path, [&] { properties = element_properties(types[t]); });
    if (properties.dim < 3) continue;
    if (types[t] != kGmshHex8) {
      throw InputError(path.string() + ": element " + std::to_string(element_tags[t].front()) +
                       " is a " + properties.name + "; only 8-node hexahedra are supported");
    }
    for (std::size_t e = 0; e < element_tags[t].size(); ++e) {
      std::array<int, 8> hex{};
      for (int k = 0; k < 8; ++k) {
        const auto found = node_index.find(element_nodes[t][8 * e + static_cast<std::size_t>(k)]);
        if (found == node_index.end()) {
          throw InputError(path.string() + ": element " + std::to_string(element_tags[t][e]) +
                           " uses a node the file does not define");
        }
        hex[static_cast<std::size_t>(k)] = found->second;
      }
      mesh.hexes.push_back(hex);
      mesh.element_tags.push_back(element_tags[t][e]);
    }
  }
  if (mesh.hexes.empty()) {
    throw InputError(path.string() + ": no hexahedra");
  }
  return mesh;
}

std::vector<Eigen::Vector3d> gmsh_hex_nodes(int order) {
  const GmshSession session;
  std::vector<Eigen::Vector3d> nodes;
  with_gmsh_errors("gmsh", [&] {
    const ElementProperties p =
        element_properties(gmsh::model::mesh::getElementType("Hexahedron", order));
    const std::vector<double>& reference = p.reference;
    for (int n = 0; n < p.num_nodes; ++n) {
      const Eigen::Vector3d x(reference[3 * static_cast<std::size_t>(n)],
                              reference[3 * static_cast<std::size_t>(n) + 1],
                              reference[3 * static_cast<std::size_t>(n) + 2]);
      nodes.push_back((x + Eigen::Vector3d::Ones()) / 2);  // Gmsh's reference cube is [-1, 1]^3
    }
  });
  return nodes;
}

void write_gmsh_hex(const std::filesystem::path& path, const LagrangeHexMesh& mesh) {
  std::vector<std::size_t> gmsh_to_lattice;
  for (const Eigen::Vector3d& x : gmsh_hex_nodes(mesh.order)) {
    const auto index = [&](double t) { return static_cast<int>(std::lround(t * mesh.order)); };
    gmsh_to_lattice.push_back(lattice_index(mesh.order, index(x.x()), index(x.y()), index(x.z())));
  }
  std::vector<std::size_t> node_tags(mesh.nodes.size());
  std::vector<double> coords;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    node_tags[i] = i + 1;
    coords.insert(coords.end(), mesh.nodes[i].data(), mesh.nodes[i].data() + 3);
  }
  std::vector<std::size_t> element_tags;
  std::vector<std::size_t> element_nodes;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    element_tags.push_back(e + 1);
    for (std::size_t lattice : gmsh_to_lattice) {
      element_nodes.push_back(mesh.elements[e][lattice] + 1);
    }
  }

  // Gmsh writes to a path: to a file in a folder only this process can use first (mkdtemp),
  // copied into place atomically.
  const ScratchFolder scratch_folder;
  const std::filesystem::path scratch = scratch_folder.path / "hex.msh";
  const GmshSession session;
  with_gmsh_errors(path, [&] {
    gmsh::model::add("meshspline");
    const int volume = gmsh::model::addDiscreteEntity(3);
    gmsh::model::mesh::addNodes(3, volume, node_tags, coords);
    gmsh::model::mesh::addElementsByType(
        volume, gmsh::model::mesh::getElementType("Hexahedron", mesh.order), element_tags,
        element_nodes);
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::write(scratch.string());
  });
  std::ifstream in(scratch, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof())
    throw InputError(path.string() + ": cannot read back what Gmsh wrote to " + scratch.string());
  in.close();
  base::write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace meshspline::hexmesh
