#pragma once
// Unit normals at the vertices of a PolyMesh: from the file where it gives them, estimated
// otherwise.
#include <vector>

#include <Eigen/Core>

#include "meshspline/mesh.hpp"
#include "meshspline/mesh_report.hpp"

namespace meshspline {

// Corner normals of one vertex count as disagreeing when one is further than this from
// their mean.
inline constexpr double kNormalAgreementDegrees = 1e-3;

enum class NormalSource { kFile, kEstimated, kFileAndEstimated };

struct VertexNormals {
  std::vector<Eigen::Vector3d> normals;  // unit length (zero only on degenerate rings), per vertex
  NormalSource source = NormalSource::kEstimated;
  std::size_t estimated = 0;        // vertices without a file normal, estimated
  CornerNormalAgreement agreement;  // of the file's corner normals
};

// Seed 000, Sec. 4: N = [[ sum_i (v_i - v) x (v_{i+1} - v) ]] over the neighbours v_i of v in
// counter-clockwise order; at a boundary vertex the pair across the boundary is left out.
// Where the sum vanishes (a vertex of valence 2 between collinear edges), the unit sum of the
// incident faces' area vectors; zero where that vanishes too.
std::vector<Eigen::Vector3d> estimated_vertex_normals(const PolyMesh& mesh);

// The file's corner normals averaged per vertex (mean of the unit corner normals, made unit);
// vertices without one get the estimated normal.
VertexNormals vertex_normals(const PolyMesh& mesh);

}  // namespace meshspline
