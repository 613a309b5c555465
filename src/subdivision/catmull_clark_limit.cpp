#include "meshspline/catmull_clark_limit.hpp"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <string>
#include <vector>

#include "meshspline/error.hpp"

namespace meshspline {
namespace {

namespace osd = OpenSubdiv::OPENSUBDIV_VERSION;
using Surface = osd::Bfr::Surface<double>;
using RefinerFactory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;

struct FaceSurface {
  Surface surface;
  std::vector<double> patch_points;  // x, y, z of each of surface.GetNumPatchPoints()
};

struct Corner {
  FaceId face;
  int corner = 0;
};

osd::Sdc::Options scheme_options(const CatmullClarkOptions& options) {
  osd::Sdc::Options scheme;
  scheme.SetVtxBoundaryInterpolation(options.boundary == SubdivisionBoundary::kEdgeOnly
                                         ? osd::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                         : osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  return scheme;
}

std::unique_ptr<osd::Far::TopologyRefiner> make_refiner(const PolyMesh& mesh,
                                                        const CatmullClarkOptions& options) {
  std::vector<int> sizes;
  std::vector<int> indices;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::vector<HalfedgeId> corners = mesh.face_halfedges(FaceId(f));
    sizes.push_back(static_cast<int>(corners.size()));
    for (HalfedgeId h : corners) indices.push_back(mesh.tail(h).value);
  }
  osd::Far::TopologyDescriptor descriptor;
  descriptor.numVertices = static_cast<int>(mesh.num_vertices());
  descriptor.numFaces = static_cast<int>(mesh.num_faces());
  descriptor.numVertsPerFace = sizes.data();
  descriptor.vertIndicesPerFace = indices.data();
  std::unique_ptr<osd::Far::TopologyRefiner> refiner(RefinerFactory::Create(
      descriptor, RefinerFactory::Options(osd::Sdc::SCHEME_CATMARK, scheme_options(options))));
  if (!refiner) throw InputError("Catmull-Clark limit: OpenSubdiv cannot take the mesh's topology");
  return refiner;
}

}  // namespace

struct CatmullClarkLimit::Surfaces {
  std::vector<FaceSurface> faces;
  std::vector<Corner> vertex_corners;  // one face corner at each vertex
};

CatmullClarkLimit::CatmullClarkLimit(const PolyMesh& mesh, const CatmullClarkOptions& options) {
  if (options.refinement_level < 1 || options.refinement_level > kMaxRefinementLevel) {
    throw InputError("Catmull-Clark limit: the refinement level must be 1.." +
                     std::to_string(kMaxRefinementLevel) + ", not " +
                     std::to_string(options.refinement_level));
  }
  const std::unique_ptr<osd::Far::TopologyRefiner> refiner = make_refiner(mesh, options);
  osd::Bfr::SurfaceFactory::Options factory_options;
  factory_options.SetApproxLevelSmooth(options.refinement_level);
  factory_options.SetApproxLevelSharp(options.refinement_level);
  const osd::Bfr::RefinerSurfaceFactory<> factory(*refiner, factory_options);
  auto surfaces = std::make_shared<Surfaces>();
  surfaces->faces.resize(mesh.num_faces());
  const Surface::PointDescriptor xyz(3);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    FaceSurface& face = surfaces->faces[f];
    if (!factory.InitVertexSurface(static_cast<int>(f), &face.surface)) {
      throw InputError("Catmull-Clark limit: OpenSubdiv gives face " + std::to_string(f) +
                       " no limit surface");
    }
    face.patch_points.resize(3 * static_cast<std::size_t>(face.surface.GetNumPatchPoints()));
    face.surface.PreparePatchPoints(mesh.positions().front().data(), xyz, face.patch_points.data(),
                                    xyz);
  }
  surfaces->vertex_corners.resize(mesh.num_vertices());
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    for (HalfedgeId h : mesh.outgoing(VertexId(v))) {
      if (mesh.is_boundary(h)) continue;
      const std::vector<HalfedgeId> corners = mesh.face_halfedges(mesh.face(h));
      const auto corner = std::find(corners.begin(), corners.end(), h) - corners.begin();
      surfaces->vertex_corners[v] = {mesh.face(h), static_cast<int>(corner)};
      break;
    }
  }
  surfaces_ = std::move(surfaces);
}

std::size_t CatmullClarkLimit::num_faces() const {
  return surfaces_->faces.size();
}

int CatmullClarkLimit::num_sub_faces(FaceId f) const {
  const osd::Bfr::Parameterization parameters =
      surfaces_->faces[f.index()].surface.GetParameterization();
  return parameters.HasSubFaces() ? parameters.GetFaceSize() : 1;
}

SurfaceJet CatmullClarkLimit::evaluate(FaceId f, int sub_face, double s, double t) const {
  const FaceSurface& face = surfaces_->faces[f.index()];
  const osd::Bfr::Parameterization parameters = face.surface.GetParameterization();
  const double st[2] = {s, t};
  double uv[2] = {s, t};
  // Bfr tiles the sub-faces at half size: its normalized sub-face coordinates (Ptex's) are
  // twice the face's (u, v) (Bfr::Parameterization::ConvertNormalizedSubFaceToCoord).
  double scale = 1;
  if (parameters.HasSubFaces()) {
    parameters.ConvertNormalizedSubFaceToCoord(sub_face, st, uv);
    scale = 0.5;
  }
  SurfaceJet jet;
  face.surface.Evaluate(uv, face.patch_points.data(), Surface::PointDescriptor(3), jet.point.data(),
                        jet.su.data(), jet.sv.data(), jet.suu.data(), jet.suv.data(),
                        jet.svv.data());
  jet.su *= scale;
  jet.sv *= scale;
  jet.suu *= scale * scale;
  jet.suv *= scale * scale;
  jet.svv *= scale * scale;
  return jet;
}

SurfaceJet CatmullClarkLimit::corner_jet(FaceId f, int corner) const {
  if (num_sub_faces(f) > 1) return evaluate(f, corner, 0, 0);
  double uv[2];
  surfaces_->faces[f.index()].surface.GetParameterization().GetVertexCoord(corner, uv);
  return evaluate(f, 0, uv[0], uv[1]);
}

Eigen::Vector3d CatmullClarkLimit::vertex_position(VertexId v) const {
  const Corner& corner = surfaces_->vertex_corners[v.index()];
  return corner_jet(corner.face, corner.corner).point;
}

std::optional<Eigen::Vector3d> CatmullClarkLimit::vertex_normal(VertexId v) const {
  const Corner& corner = surfaces_->vertex_corners[v.index()];
  return unit_normal(corner_jet(corner.face, corner.corner));
}

}  // namespace meshspline
