#pragma once
// The unreadable files of tests/data/bad and what their error must say: the problem and
// where (file line or element). Shared by the mesh and the CLI tests.
#include <string>
#include <vector>

namespace meshspline::test {

struct BadInput {
  const char* file;
  std::vector<std::string> message_parts;
};

inline const std::vector<BadInput>& unreadable_inputs() {
  static const std::vector<BadInput> inputs = {
      {"empty.obj", {"empty.obj: the file is empty"}},
      {"truncated.off",
       {"truncated.off: cannot read OFF", "declares 8 vertices and 6 faces",
        "only 5 element lines"}},
      {"garbage.obj", {"garbage.obj:1: binary data"}},
      {"index_out_of_range.obj",
       {"index_out_of_range.obj:7:", "corner 3 refers to vertex 9", "4 vertices are defined"}},
      {"index_out_of_range.off",
       {"index_out_of_range.off:6:", "face 0 corner 3 '7' is not a vertex index"}},
      {"index_out_of_range.ply",
       {"index_out_of_range.ply", "face 0 refers to vertex 7", "has 3 vertices"}},
      {"negative_past_start.obj",
       {"negative_past_start.obj:5:", "corner 3 refers to vertex before the first one"}},
      {"zero_index.obj", {"zero_index.obj:4:", "corner 1 '0' has index 0"}},
      {"bad_corner_token.obj", {"bad_corner_token.obj:4:", "corner 2 '2x' is not an index"}},
      {"nan_coordinate.obj", {"nan_coordinate.obj:3:", "coordinate 1 is nan, not a finite number"}},
      {"inf_coordinate.obj", {"inf_coordinate.obj:2:", "coordinate 2 is inf, not a finite number"}},
      {"inf_coordinate.off", {"inf_coordinate.off", "line 4 '1 inf 0'"}},
      {"huge_coordinate.obj",
       {"huge_coordinate.obj: vertex 2 (line 4)", "larger in magnitude than 1e150"}},
      {"huge_coordinate.off", {"huge_coordinate.off: vertex 2", "larger in magnitude than 1e150"}},
      {"nan_coordinate.ply", {"nan_coordinate.ply", "line 11 '1 nan 0'"}},
      {"two_vertex_face.obj", {"two_vertex_face.obj:5:", "face has 2 corners, at least 3"}},
      {"unterminated_line.obj", {"unterminated_line.obj:5:", "vertex has 2 coordinates"}},
      {"wrong_header.ply", {"wrong_header.ply", "no 'end_header' line"}},
      {"not_ply.ply", {"not_ply.ply:1: not a PLY file"}},
      // found by scripts/mutation-fuzz: CGAL's PLY reader crashed on both
      {"misspelled_header_keyword.ply",
       {"misspelled_header_keyword.ply:3:", "'elepent' is no PLY header keyword"}},
      {"property_before_element.ply",
       {"property_before_element.ply:3:", "a property before any element"}},
      // found by scripts/fuzz: CGAL's readers met undefined behaviour on these
      {"end_header_prefix.ply",
       {"end_header_prefix.ply:3:", "'end_headerx' is no PLY header keyword"}},
      {"integer_coordinate.ply",
       {"integer_coordinate.ply:4:", "vertex property x is int",
        "coordinates and normals must be float or double"}},
      {"continued_face_takes_the_last.off",
       {"continued_face_takes_the_last.off: cannot read OFF: the file ends before face 1 of the "
        "2"}},
      {"vertex_not_a_number.off",
       {"vertex_not_a_number.off:4: vertex 1 '1 x 0' does not begin with its three coordinates"}},
      {"control_byte.off",
       {"control_byte.off: cannot read OFF: line 6 holds binary data",
        "the header does not say OFF BINARY"}},
      {"stl_wrong_count.stl",
       {"stl_wrong_count.stl", "header says 10 triangles", "184 bytes (room for 2 triangles)"}},
      {"truncated_ascii.stl", {"truncated_ascii.stl:6:", "without 'endsolid'"}},
      {"malformed_ascii.stl", {"malformed_ascii.stl: cannot read STL: not valid ASCII STL"}},
      {"truncated_binary.ply",
       {"truncated_binary.ply: cannot read PLY: the file ends (byte 220) before all the elements"}},
      {"index_too_large.obj",
       {"index_too_large.obj:4:",
        "corner 3 '99999999999999': index '99999999999999' is out of range"}},
      {"unknown_format.xyz", {"unknown_format.xyz", "unknown mesh format '.xyz'"}},
  };
  return inputs;
}

// A vertex line whose first coordinate has ten million digits (written at run time).
inline std::string huge_number_obj() {
  return "v 1" + std::string(10'000'000, '7') + " 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
}

}  // namespace meshspline::test
