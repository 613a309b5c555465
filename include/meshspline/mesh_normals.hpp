#pragma once
// Unit normals at the vertices of a PolyMesh: from the file where it gives usable ones,
// estimated otherwise, as a NormalPolicy says.
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "meshspline/ids.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_report.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {

// Corner normals of one vertex count as disagreeing when one is further than this from
// their mean.
inline constexpr double kNormalAgreementDegrees = 1e-3;

// Which normals the builds interpolate.
enum class NormalPolicy {
  kAuto,       // the file's normal where it is usable (and consistent with every face at the
               // vertex: less than 90 degrees from each face's normal), estimated elsewhere
  kFile,       // the file's normals as they are (a method refuses those it cannot use); estimated
               // only where the file gives none; an error where a face names a normal the file
               // does not define
  kEstimated,  // estimated everywhere; the file's normals are ignored
};

// "auto", "file" or "estimated"; `option` names the setting in the InputError otherwise
// ("--normals must be auto, file or estimated, not 'x'").
NormalPolicy normal_policy(std::string_view name, std::string_view option);

enum class NormalSource { kFile, kEstimated, kFileAndEstimated };

// A vertex where the file's normal is not used.
enum class NormalDefect {
  kMissing,     // the file gives none there (or a zero one, or one it does not define)
  kFacingAway,  // 90 degrees or more from the normal of a face at the vertex (kAuto only)
};

struct ReplacedNormal {
  VertexId vertex;  // as the soup numbers it (PolyMesh::source_vertex)
  NormalDefect defect = NormalDefect::kMissing;
  FaceId face;         // kFacingAway: the face furthest from the normal
  double degrees = 0;  // kFacingAway: the angle between the normal and that face's normal
};

struct VertexNormals {
  std::vector<Eigen::Vector3d> normals;  // unit length (zero only on degenerate rings), per vertex
  NormalSource source = NormalSource::kEstimated;
  std::size_t estimated = 0;        // vertices without a file normal, estimated
  CornerNormalAgreement agreement;  // of the file's corner normals
  // Vertices where the file gives normals but not a usable one there, in vertex order (empty
  // when the file gives none at all, and under kEstimated).
  std::vector<ReplacedNormal> replaced;
};

// Seed 000, Sec. 4: N = [[ sum_i (v_i - v) x (v_{i+1} - v) ]] over the neighbours v_i of v in
// counter-clockwise order; at a boundary vertex the pair across the boundary is left out.
// Where the sum vanishes (a vertex of valence 2 between collinear edges), the unit sum of the
// incident faces' area vectors; zero where that vanishes too.
std::vector<Eigen::Vector3d> estimated_vertex_normals(const PolyMesh& mesh);

// The normals of `policy`. kFile: the file's corner normals averaged per vertex (mean of the
// unit corner normals, made unit), Sec. 4's estimate at vertices without one. kAuto and
// kEstimated estimate with Sec. 4 where that is less than 90 degrees from every face at the
// vertex; elsewhere with the first of the angle-weighted mean of the face normals (Thuermer and
// Wuethrich 1998) and the centre of the cone of face normals (the normal furthest from the
// nearest face) that is, else the closest of the three (the base corners of a pyramid, where
// Sec. 4's normal lies in the base's plane; a steep ridge).
VertexNormals vertex_normals(const PolyMesh& mesh, NormalPolicy policy = NormalPolicy::kAuto);

// kFile: throws the reader's InputError (PolygonSoup::dangling_normal) when the soup's faces
// name normals the file does not define.
void require_defined_normals(const PolygonSoup& soup, NormalPolicy policy);

// One line for a warning: how many of the num_vertices vertices do not get the file's normal,
// the first few (named by `soup`'s lines where it has them) and why, and the soup's dangling
// normal indices. Empty under kEstimated, and when every vertex gets the file's normal or the
// file gives none at all and names none.
std::string describe_replaced_normals(const std::vector<ReplacedNormal>& replaced,
                                      std::size_t num_vertices, const PolygonSoup& soup,
                                      NormalPolicy policy);

}  // namespace meshspline
