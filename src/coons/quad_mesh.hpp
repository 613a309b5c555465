#pragma once
// The closed quad mesh the Coons construction runs on (seed 000 Sec. 2: after quadrangulation
// and T-corner splitting every facet is a quad), with where each element came from in the
// input mesh and the normal prescribed at each vertex.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "coons/vertex_star.hpp"
#include "meshspline/ids.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::coons {

struct QuadMesh {
  PolyMesh mesh;                    // every face has four corners
  std::vector<FaceId> source_face;  // per face: input face it is part of
  // Empty, or per face: the corners of what it is part of where that is no input face, as
  // Patch::face_corners: a pair of triangles cut into four (triangle_pairing.hpp; source_face is
  // the first) or a triangle made by flipping the edge of a cap (cap_flips.hpp; source_face
  // invalid).
  std::vector<std::array<VertexId, 4>> source_corners;
  std::vector<EdgeId> source_edge;      // per edge: input edge, invalid if added
  std::vector<VertexId> source_vertex;  // per vertex: input vertex, invalid if added
  std::vector<std::optional<Eigen::Vector3d>> normals;  // per vertex: prescribed unit normal
};

// Throws InputError saying what is wrong, where, and which method could take the mesh instead,
// unless the soup is a closed, manifold, consistently oriented mesh without degenerate faces.
void validate_coons_input(const PolygonSoup& soup);

// A vertex named for messages: the input vertex it is, or where the quadrangulation added it.
std::string describe_quad_vertex(const QuadMesh& quads, VertexId v);

// A face named for messages: the input face, or the flipped triangle, that it is made from.
std::string describe_quad_face(const QuadMesh& quads, FaceId f);

// Throws InputError naming a vertex of valence below 3 (one of valence 2 in the input whose two
// facets the T-corner splits could not split at it).
void validate_valences(const QuadMesh& quads);

// The normals of a PolyMesh's vertices that its file prescribes (none when it gives none).
std::vector<std::optional<Eigen::Vector3d>> prescribed_normals(const PolyMesh& mesh);

// Position of each halfedge in the counter-clockwise list of its tail: edge index i of
// VertexStar::neighbours.
std::vector<int> outgoing_index(const PolyMesh& mesh);

// The star of every vertex: neighbours counter-clockwise from PolyMesh::halfedge(v) by
// rotate(), so neighbour i is head(outgoing(v)[i]) and sector i is face(outgoing(v)[i]).
std::vector<VertexStar> vertex_stars(const QuadMesh& quads);

}  // namespace meshspline::coons
