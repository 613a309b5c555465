#pragma once
// Tessellations as OBJ (positions, normals, triangles) and PLY (the same plus per-vertex
// float properties k1, k2, mean, gauss), ascii or binary little-endian.
#include <iosfwd>
#include <string>

#include "io/tessellation.hpp"

namespace meshspline::io {

// `comment` lines go into the file header (OBJ '#', PLY 'comment').
void write_obj(std::ostream& out, const Tessellation& mesh, const std::string& comment);

// Written by CGAL's PLY writer; throws InputError if the triangles do not form a manifold
// (CGAL's Surface_mesh refuses such a face).
void write_ply(std::ostream& out, const Tessellation& mesh, const std::string& comment,
               bool binary);

}  // namespace meshspline::io
