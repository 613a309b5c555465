#include <gtest/gtest.h>

#include <cstdint>

#include "bad_inputs.hpp"
#include "mesh_test_data.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {
namespace {

std::string read_error(const std::filesystem::path& path) {
  try {
    read_polygon_soup(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(read without error)";
}

TEST(BadInputs, EachUnreadableFileNamesTheProblemAndWhere) {
  for (const test::BadInput& input : test::unreadable_inputs()) {
    const std::string message = read_error(test::bad(input.file));
    for (const std::string& part : input.message_parts) {
      EXPECT_NE(message.find(part), std::string::npos)
          << input.file << ": '" << message << "' lacks '" << part << "'";
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(BadInputs, TenMillionDigitNumber) {
  const std::string message = read_error(test::scratch_file("huge.obj", test::huge_number_obj()));
  EXPECT_NE(message.find("huge.obj:1: vertex coordinate 1 '1777"), std::string::npos) << message;
  EXPECT_NE(message.find("(10000001 characters)' is out of the range of a double"),
            std::string::npos)
      << message;
}

// A tetrahedron in OFF with the given header counts line and the given last face line.
std::string tetrahedron_off(const std::string& counts, const std::string& last_face) {
  return "OFF\n" + counts + "\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n" +
         last_face + "\n";
}

// The message for an OFF (or, with the extension given, another) file with these bytes, the
// file's name at its start replaced by "FILE".
std::string error_naming(const std::string& bytes, const std::string& extension = ".off") {
  const std::filesystem::path path = test::scratch_file("bad" + extension, bytes);
  std::string message = read_error(path);
  if (message.rfind(path.string(), 0) == 0) message.replace(0, path.string().size(), "FILE");
  return message;
}

TEST(BadInputs, OffTetrahedronReads) {
  const PolygonSoup soup =
      read_polygon_soup(test::scratch_file("tet.off", tetrahedron_off("4 4 6", "3 0 3 2")));
  EXPECT_EQ(soup.positions.size(), 4u);
  ASSERT_EQ(soup.faces.size(), 4u);
  EXPECT_EQ(soup.faces[3], (std::vector<VertexId>{VertexId(0), VertexId(3), VertexId(2)}));
}

// CGAL reserves memory by the header's counts: counts beyond the lines of the file are refused
// before CGAL reads (2e9 ended in a bare std::bad_alloc, 1e8 faces took 2.4 GB first).
TEST(BadInputs, OffHeaderCountsBeyondTheFileNameTheHeaderLine) {
  EXPECT_EQ(error_naming("# two billion\nOFF\n2000000000 2000000000 0\n0 0 0\n"),
            "FILE: cannot read OFF: line 3 (the header) declares 2000000000 vertices and "
            "2000000000 faces, but the file has only 1 element lines (truncated?)");
  EXPECT_EQ(error_naming(tetrahedron_off("4 5 6", "3 0 3 2")),
            "FILE: cannot read OFF: line 2 (the header) declares 4 vertices and 5 faces, but the "
            "file has only 8 element lines (truncated?)");
}

TEST(BadInputs, OffNegativeOrFractionalCountsAndIndices) {
  EXPECT_EQ(error_naming(tetrahedron_off("-4 4 6", "3 0 3 2")),
            "FILE: cannot read OFF: line 2 declares -4 vertices and 4 faces: a count cannot be "
            "negative");
  EXPECT_EQ(error_naming(tetrahedron_off("4.5 4 6", "3 0 3 2")),
            "FILE: cannot read OFF: line 2 '4.5 4 6' does not begin with the vertex and face "
            "counts (two whole numbers)");
  EXPECT_EQ(error_naming(tetrahedron_off("4 4 6", "3 0 1.5 2")),
            "FILE:10: face 3 corner 2 '1.5' is not a vertex index (a whole number from 0 to 3)");
  EXPECT_EQ(error_naming(tetrahedron_off("4 4 6", "4 0 3 2")),
            "FILE:10: face 3 declares 4 corners but lists 3");
}

// An ASCII file that ends early was blamed on its last, valid line.
TEST(BadInputs, AsciiPlyThatEndsEarlySaysSo) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(error_naming(header + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n", ".ply"),
            "FILE: cannot read PLY: the file ends (line 14) before all the elements its header "
            "declares (truncated?)");
  EXPECT_EQ(error_naming(header + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 x 3\n", ".ply"),
            "FILE: cannot read PLY: line 15 '3 0 x 3' has a malformed or out-of-range value");
}

// Binary OFF is left to CGAL; running out of memory on its counts is an InputError too.
TEST(BadInputs, OffBinaryHeaderCountsBeyondMemoryAreAnInputError) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's allocator aborts on a failed allocation instead of throwing";
#endif
  std::string bytes = "OFF BINARY\n";
  for (const std::uint32_t count : {2000000000u, 2000000000u, 0u, 0u, 0u, 0u})
    for (int shift = 24; shift >= 0; shift -= 8) bytes += static_cast<char>(count >> shift);
  EXPECT_EQ(error_naming(bytes),
            "FILE: cannot read OFF: out of memory (does the header declare more elements than "
            "the file holds?)");
}

TEST(BadInputs, MissingFile) {
  EXPECT_NE(read_error(test::bad("does_not_exist.obj")).find("does_not_exist.obj: no such file"),
            std::string::npos);
}

}  // namespace
}  // namespace meshspline
