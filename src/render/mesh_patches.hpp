#pragma once
// An input mesh drawn with the same renderer as the results: every face as flat bilinear
// patches (a quad as one, possibly twisted; a triangle as one with a collapsed side; a larger
// face as a fan of triangles about its vertex centroid).
#include "meshspline/mesh_soup.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::render {

PatchSet mesh_as_patches(const PolygonSoup& soup);

}  // namespace meshspline::render
