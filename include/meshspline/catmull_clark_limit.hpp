#pragma once
// The Catmull-Clark limit surface of a PolyMesh (Catmull and Clark 1978), evaluated exactly
// where it is a bicubic B-spline and by OpenSubdiv's Bfr near extraordinary vertices (adaptive
// refinement ending in Gregory patches). Every face is one quad of parameters, or for a face of
// another degree n (a triangle, an n-gon) n quad sub-faces, one at each corner, as the first
// Catmull-Clark step makes them. The surface is the fairness reference of the shape measures
// (docs/measuring-smoothness.md, "The subdivision reference") and a source of fair vertex data.
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "meshspline/ids.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/surface_jet.hpp"

namespace meshspline {

// How the surface ends at a boundary (OpenSubdiv's Sdc::Options::VtxBoundaryInterpolation).
enum class SubdivisionBoundary {
  kEdgeOnly,       // boundary edges are B-spline curves; a corner (valence 2) is rounded off
  kEdgeAndCorner,  // the same, and the surface passes through every corner
};

inline constexpr int kMaxRefinementLevel = 10;  // Bfr gave wrong derivatives at level 12

struct CatmullClarkOptions {
  SubdivisionBoundary boundary = SubdivisionBoundary::kEdgeAndCorner;
  // Bfr's approximation level (smooth and sharp): around an extraordinary vertex the surface is
  // exact B-spline pieces down to this level and one Gregory patch below it, whose derivatives
  // OpenSubdiv approximates (without OPENSUBDIV_GREGORY_EVAL_TRUE_DERIVATIVES, as Debian builds
  // it). At 8 that patch is within 2^-7 of the corner in (sub-)face parameters, closer than any
  // sample or quadrature node of the default CurvatureSampling. 1..kMaxRefinementLevel.
  int refinement_level = 8;
};

// A value: copies share the immutable surface data. Evaluation is thread-safe.
class CatmullClarkLimit {
 public:
  // Throws InputError for a refinement level out of range, or naming the face OpenSubdiv gives
  // no limit surface.
  explicit CatmullClarkLimit(const PolyMesh& mesh, const CatmullClarkOptions& options = {});

  std::size_t num_faces() const;
  int num_sub_faces(FaceId f) const;  // 1 for a quad, else the degree

  // The jet at (s, t) in [0, 1]^2 of a (sub-)face, derivatives with respect to (s, t). A quad
  // is one face with corner k of face_halfedges(f) at (0, 0), (1, 0), (1, 1), (0, 1) for
  // k = 0..3. Otherwise sub-face k lies at corner k: the corner at (0, 0), the midpoint of the
  // edge to corner k + 1 at (1, 0), the face's centre at (1, 1), the midpoint of the edge to
  // corner k - 1 at (0, 1).
  SurfaceJet evaluate(FaceId f, int sub_face, double s, double t) const;

  // The jet at corner k of face f, in the parameters of that corner's (sub-)face.
  SurfaceJet corner_jet(FaceId f, int corner) const;

  // The limit point of a mesh vertex and the limit normal there (empty where the surface has
  // no tangent plane).
  Eigen::Vector3d vertex_position(VertexId v) const;
  std::optional<Eigen::Vector3d> vertex_normal(VertexId v) const;

 private:
  struct Surfaces;
  std::shared_ptr<const Surfaces> surfaces_;
};

}  // namespace meshspline
