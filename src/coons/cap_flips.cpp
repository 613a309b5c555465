#include "coons/cap_flips.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "mesh/source_edges.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;
using Triangle = std::array<VertexId, 3>;
using EdgeKey = std::pair<int, int>;

EdgeKey key(VertexId a, VertexId b) {
  return std::minmax(a.value, b.value);
}

class Flipper {
 public:
  explicit Flipper(const PolyMesh& mesh) : mesh_(mesh) {
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
      std::vector<VertexId> corners;
      for (const HalfedgeId h : mesh.face_halfedges(FaceId(f))) corners.push_back(mesh.tail(h));
      faces_.push_back(std::move(corners));
    }
    for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
      const HalfedgeId h = mesh.halfedge(EdgeId(e));
      edges_.insert(key(mesh.tail(h), mesh.head(h)));
    }
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
      valence_.push_back(static_cast<int>(mesh.valence(VertexId(v))));
    flipped_.assign(faces_.size(), false);
  }

  // One pass over the edges between two triangles, in the order of their vertex pairs; a
  // triangle changes at most once per pass. Returns the number of flips.
  int pass() {
    // The triangle on the left of each directed edge, with the corner opposite it.
    std::map<std::pair<int, int>, std::pair<std::size_t, VertexId>> left;
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      if (faces_[f].size() != 3) continue;
      for (int k = 0; k < 3; ++k)
        left[{faces_[f][k].value, faces_[f][(k + 1) % 3].value}] = {f, faces_[f][(k + 2) % 3]};
    }
    std::vector<bool> changed(faces_.size(), false);
    int flips = 0;
    for (const auto& [ab, f_c] : left) {
      if (ab.first > ab.second) continue;
      const auto across = left.find({ab.second, ab.first});
      if (across == left.end()) continue;
      const auto [f, c] = f_c;
      const auto [g, d] = across->second;
      if (changed[f] || changed[g] || c == d || edges_.contains(key(c, d))) continue;
      const VertexId a(ab.first), b(ab.second);
      if (valence_[a.index()] <= 3 || valence_[b.index()] <= 3) continue;
      const Triangle before_f{a, b, c}, before_g{b, a, d}, after_f{a, d, c}, after_g{b, c, d};
      if (std::max(angle(a, c, b), angle(b, d, a)) < kMinCapAngle) continue;
      if (!(smallest_angle(after_f, after_g) > smallest_angle(before_f, before_g))) continue;
      const Vector3d nf = normal(before_f), ng = normal(before_g);
      const Vector3d mf = normal(after_f), mg = normal(after_g);
      const double fold = std::cos(kMaxFlipFold);
      if (!(nf.dot(ng) >= fold && mf.dot(mg) >= fold && mf.dot(nf + ng) > 0 && mg.dot(nf + ng) > 0))
        continue;
      faces_[f] = {after_f.begin(), after_f.end()};
      faces_[g] = {after_g.begin(), after_g.end()};
      changed[f] = changed[g] = true;
      edges_.erase(key(a, b));
      edges_.insert(key(c, d));
      for (const auto& [v, change] :
           {std::pair(a, -1), std::pair(b, -1), std::pair(c, 1), std::pair(d, 1)})
        valence_[v.index()] += change;
      flipped_[f] = flipped_[g] = true;
      ++flips;
    }
    return flips;
  }

  FlippedMesh result(int flips) const {
    PolygonSoup soup;
    soup.positions = mesh_.positions();
    soup.faces = faces_;
    FlippedMesh flipped{PolyMesh(soup), {}, {}, flips};
    for (std::size_t f = 0; f < faces_.size(); ++f)
      flipped.source_face.push_back(flipped_[f] ? FaceId() : FaceId(f));
    flipped.source_edge = mesh::source_edges(flipped.mesh, mesh_);
    return flipped;
  }

 private:
  // The angle at b of the triangle (a, b, c).
  double angle(VertexId a, VertexId b, VertexId c) const {
    const Vector3d u = mesh_.position(a) - mesh_.position(b);
    const Vector3d w = mesh_.position(c) - mesh_.position(b);
    return std::atan2(u.cross(w).norm(), u.dot(w));
  }

  double smallest_angle(const Triangle& t, const Triangle& s) const {
    double smallest = std::numbers::pi;
    for (const Triangle& x : {t, s}) {
      for (int k = 0; k < 3; ++k)
        smallest = std::min(smallest, angle(x[(k + 2) % 3], x[k], x[(k + 1) % 3]));
    }
    return smallest;
  }

  Vector3d normal(const Triangle& t) const {
    const Vector3d& p = mesh_.position(t[0]);
    return (mesh_.position(t[1]) - p).cross(mesh_.position(t[2]) - p).normalized();
  }

  const PolyMesh& mesh_;
  std::vector<std::vector<VertexId>> faces_;
  std::set<EdgeKey> edges_;
  std::vector<int> valence_;
  std::vector<bool> flipped_;
};

}  // namespace

FlippedMesh flip_caps(const PolyMesh& mesh) {
  Flipper flipper(mesh);
  int flips = 0;
  for (int more = flipper.pass(); more > 0; more = flipper.pass()) flips += more;
  return flipper.result(flips);
}

}  // namespace meshspline::coons
