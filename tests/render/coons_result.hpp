#pragma once
// G2 and G1 Coons results of corpus meshes, built through the coons API as `meshspline build`
// does.
#include <string>

#include "coons/coons_build.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::render {

inline PatchSet coons_result(const std::string& corpus_path, coons::CoonsMethod method,
                             coons::TangentMethod tangents = coons::TangentMethod::spread) {
  const PolyMesh input(
      read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/" + corpus_path));
  coons::CoonsOptions options;
  options.method = method;
  options.tangents.method = tangents;
  coons::QuadrangulationOptions quadrangulation;
  quadrangulation.tangents = options.tangents;
  return coons::build_coons(coons::quadrangulate(input, quadrangulation), options).patches;
}

}  // namespace meshspline::render
