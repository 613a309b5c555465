#pragma once
// Validation of a polygon soup: everything that makes a mesh unfit for the surface methods
// (open, non-manifold, inconsistently oriented, degenerate, duplicated), found and counted,
// never fixed silently. It works on the soup, so it reports on meshes a PolyMesh cannot hold.
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "meshspline/ids.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {

// Two vertices count as duplicates when closer than this times the bounding-box diagonal.
inline constexpr double kDuplicateVertexRelTolerance = 1e-12;
// A face is of zero area when its vector area is below this times the squared diagonal.
inline constexpr double kZeroAreaRelTolerance = 1e-14;

struct NonManifoldEdge {
  VertexId a, b;
  std::vector<FaceId> faces;  // more than two
};

// An edge that two faces traverse in the same direction.
struct OrientationConflict {
  VertexId a, b;
  FaceId first, second;
};

// Two faces with the same corners in opposite orders: a face and its back, enclosing nothing.
struct BackToBackFaces {
  FaceId first, second;
};

// An edge of one face only, as that face runs along it.
struct BoundaryEdge {
  VertexId tail, head;
  FaceId face;
};

enum class Degeneracy { kRepeatedVertex, kZeroArea };

struct DegenerateFace {
  FaceId face;
  Degeneracy reason;
};

// A corner whose sides turn against the face's vector area (Newell's normal): the inside angle
// there is more than 180 degrees, in a concave face, or the face is twisted (a bow-tie quad). No
// surface patch has such a corner: at its corners a regular patch spans less than a half-plane.
struct ReflexCorner {
  FaceId face;
  VertexId vertex;
};

struct DuplicateVertex {
  VertexId vertex;
  VertexId same_as;  // the lowest-numbered vertex at the same place
};

// Normals given per face corner, averaged per vertex.
struct CornerNormalAgreement {
  std::size_t vertices_with_normals = 0;
  std::size_t disagreeing_vertices = 0;  // whose corners give different normals
  double max_angle_degrees = 0.0;        // largest angle between a corner normal and the mean
};

struct MeshReport {
  std::size_t vertices_in_file = 0;
  std::size_t vertices = 0;  // referenced by a face
  std::size_t faces = 0;
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;
  std::size_t boundary_loops = 0;
  std::size_t connected_components = 0;
  bool closed = false;
  bool manifold = false;      // no edge in more than two faces, every vertex one fan of faces
  bool oriented = false;      // every interior edge traversed once each way
  bool orientable = false;    // faces can be flipped so that it is oriented
  long euler = 0;             // V - E + F over referenced vertices
  std::optional<long> genus;  // sum over components of (2 - chi)/2; closed orientable manifolds
  std::map<std::size_t, std::size_t> face_sizes;  // corners -> faces
  std::map<std::size_t, std::size_t> valences;    // edges at a vertex -> vertices
  std::size_t valence_min = 0;
  std::size_t valence_max = 0;
  std::vector<BoundaryEdge> boundary;                // every boundary edge, ordered by its vertices
  std::vector<VertexId> interior_valence2_vertices;  // two edges, neither on the boundary
  std::vector<NonManifoldEdge> nonmanifold_edges;
  std::vector<VertexId> nonmanifold_vertices;  // faces around it form more than one fan
  std::vector<OrientationConflict> orientation_conflicts;
  std::vector<BackToBackFaces> back_to_back_faces;
  std::vector<DegenerateFace> degenerate_faces;
  std::vector<ReflexCorner> reflex_corners;  // of faces that are not degenerate
  std::vector<DuplicateVertex> duplicate_vertices;
  std::vector<VertexId> isolated_vertices;
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();
  double diagonal = 0.0;
  std::optional<CornerNormalAgreement> file_normals;  // when the file gives normals
};

MeshReport validate(const PolygonSoup& soup);

// Throws InputError, naming the face and both vertices, when two different vertices of a face
// edge lie within kDuplicateVertexRelTolerance times the diagonal of each other: no method can
// give such an edge a tangent, and their own errors then name a wrong cause.
void require_no_zero_length_edges(const PolygonSoup& soup);

}  // namespace meshspline
