#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "mesh_test_data.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {
namespace {

std::vector<std::vector<int>> face_indices(const PolygonSoup& soup) {
  std::vector<std::vector<int>> faces;
  for (const auto& f : soup.faces) {
    faces.emplace_back();
    for (VertexId v : f) faces.back().push_back(v.value);
  }
  return faces;
}

TEST(ReadObj, CornerFormsNegativeIndicesAndNgons) {
  const auto path = test::scratch_file("forms.obj",
                                       "v 0 0 0\n"
                                       "v 1 0 0\n"
                                       "v 1 1 0\n"
                                       "vt 0 0\n"
                                       "vn 0 0 1\n"
                                       "vn 0 0.6 0.8\n"
                                       "f 1 2 3\n"
                                       "f 1//1 2//2 3//1\n"
                                       "f 1/1/2 2/1/2 3/1/1\n"
                                       "v 0 1 0\n"
                                       "v -1 0.5 0\n"
                                       "f -5 -4 -3 -2 -1\n"
                                       "f 1/1 2/1 3/1");  // no final newline
  const PolygonSoup soup = read_polygon_soup(path);
  ASSERT_EQ(soup.positions.size(), 5u);
  EXPECT_EQ(soup.positions[4], Eigen::Vector3d(-1, 0.5, 0));
  EXPECT_EQ(face_indices(soup), (std::vector<std::vector<int>>{
                                    {0, 1, 2}, {0, 1, 2}, {0, 1, 2}, {0, 1, 2, 3, 4}, {0, 1, 2}}));
  ASSERT_EQ(soup.normals.size(), 2u);
  EXPECT_EQ(soup.normals[1], Eigen::Vector3d(0, 0.6, 0.8));
  ASSERT_EQ(soup.corner_normals.size(), 5u);
  EXPECT_EQ(soup.corner_normals[0], (std::vector<std::int32_t>{-1, -1, -1}));
  EXPECT_EQ(soup.corner_normals[1], (std::vector<std::int32_t>{0, 1, 0}));
  EXPECT_EQ(soup.corner_normals[2], (std::vector<std::int32_t>{1, 1, 0}));
  EXPECT_EQ(soup.face_lines, (std::vector<std::int32_t>{7, 8, 9, 12, 13}));
  EXPECT_EQ(soup.vertex_lines, (std::vector<std::int32_t>{1, 2, 3, 10, 11}));
}

// Coordinates are the doubles nearest to the decimal text (tinyobjloader alone reads 0.6 and 0.3
// one unit in the last place off).
TEST(ReadObj, ReadsCorrectlyRoundedDoubles) {
  const auto path = test::scratch_file("precise.obj",
                                       "v 0.6 0.3 -3.0000000000000004\n"
                                       "v 1e-300 0.1234567890123456 0\nv 0 1 0\nf 1 2 3\n");
  const PolygonSoup soup = read_polygon_soup(path);
  EXPECT_EQ(soup.positions[0], Eigen::Vector3d(0.6, 0.3, -3.0000000000000004));
  EXPECT_EQ(soup.positions[1], Eigen::Vector3d(1e-300, 0.1234567890123456, 0));
}

// The cube of the corpus written in another format must read back as the same soup.
class OtherFormats : public ::testing::Test {
 protected:
  PolygonSoup cube = read_polygon_soup(test::corpus("generated/cube.obj"));

  std::string off() const {
    std::ostringstream s;
    s << "OFF\n# comment\n" << cube.positions.size() << ' ' << cube.faces.size() << " 0\n";
    for (const auto& p : cube.positions) s << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for (const auto& f : cube.faces) {
      s << f.size();
      for (VertexId v : f) s << ' ' << v.value;
      s << '\n';
    }
    return s.str();
  }

  std::string ply(bool binary) const {
    std::ostringstream s;
    s << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "element vertex " << cube.positions.size()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << cube.faces.size() << "\nproperty list uchar int vertex_indices\n"
      << "end_header\n";
    for (const auto& p : cube.positions) {
      if (binary) {
        s.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(double));
      } else {
        s << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
      }
    }
    for (const auto& f : cube.faces) {
      if (binary) {
        const unsigned char n = static_cast<unsigned char>(f.size());
        s.write(reinterpret_cast<const char*>(&n), 1);
        for (VertexId v : f) s.write(reinterpret_cast<const char*>(&v.value), sizeof(std::int32_t));
      } else {
        s << f.size();
        for (VertexId v : f) s << ' ' << v.value;
        s << '\n';
      }
    }
    return s.str();
  }
};

TEST_F(OtherFormats, OffAndPlyReadBackTheCube) {
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"cube.off", off()},
                                   {"cube_ascii.ply", ply(false)},
                                   {"cube_binary.ply", ply(true)}}) {
    const PolygonSoup soup = read_polygon_soup(test::scratch_file(name, text));
    EXPECT_EQ(soup.positions, cube.positions) << name;
    EXPECT_EQ(face_indices(soup), face_indices(cube)) << name;
  }
}

TEST_F(OtherFormats, PlyAndOffVertexNormalsBecomeCornerNormals) {
  std::ostringstream ply, off;
  ply.precision(17);
  off.precision(17);
  ply << "ply\nformat ascii 1.0\nelement vertex " << cube.positions.size()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "property double nx\nproperty double ny\nproperty double nz\n"
      << "element face " << cube.faces.size() << "\nproperty list uchar int vertex_indices\n"
      << "end_header\n";
  off << "NOFF\n" << cube.positions.size() << ' ' << cube.faces.size() << " 0\n";
  for (std::size_t v = 0; v < cube.positions.size(); ++v) {
    const Eigen::Vector3d& p = cube.positions[v];
    const Eigen::Vector3d& n = cube.normals[v];  // cube.obj gives vertex i normal i
    for (std::ostringstream* s : {&ply, &off}) {
      *s << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << n.x() << ' ' << n.y() << ' ' << n.z()
         << '\n';
    }
  }
  for (const auto& f : cube.faces) {
    for (std::ostringstream* s : {&ply, &off}) {
      *s << f.size();
      for (VertexId v : f) *s << ' ' << v.value;
      *s << '\n';
    }
  }
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"normals.ply", ply.str()},
                                   {"normals.off", off.str()}}) {
    const PolygonSoup soup = read_polygon_soup(test::scratch_file(name, text));
    EXPECT_EQ(soup.normals, cube.normals) << name;
    EXPECT_EQ(soup.corner_normals, cube.corner_normals) << name;
  }
}

TEST(ReadStl, AsciiAndBinaryGiveTheSameSharedVertices) {
  // Two triangles of a unit square; STL repeats the shared corners, the reader merges them.
  const std::vector<std::array<float, 9>> triangles = {{0, 0, 0, 1, 0, 0, 1, 1, 0},
                                                       {0, 0, 0, 1, 1, 0, 0, 1, 0}};
  std::ostringstream ascii;
  ascii << "solid square\n";
  std::string binary(80, ' ');
  std::uint32_t count = 2;
  binary.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles) {
    ascii << "facet normal 0 0 1\nouter loop\n";
    for (int k = 0; k < 3; ++k)
      ascii << "vertex " << t[3 * k] << ' ' << t[3 * k + 1] << ' ' << t[3 * k + 2] << '\n';
    ascii << "endloop\nendfacet\n";
    const float normal[3] = {0, 0, 1};
    binary.append(reinterpret_cast<const char*>(normal), 12);
    binary.append(reinterpret_cast<const char*>(t.data()), 36);
    binary.append(2, '\0');
  }
  ascii << "endsolid square\n";
  for (const auto& [name, text] :
       {std::pair<std::string, std::string>{"square_ascii.stl", ascii.str()},
        {"square_binary.stl", binary}}) {
    const PolygonSoup soup = read_polygon_soup(test::scratch_file(name, text));
    EXPECT_EQ(soup.positions.size(), 4u) << name;
    ASSERT_EQ(soup.faces.size(), 2u) << name;
    EXPECT_EQ(soup.positions[soup.faces[0][0].index()], Eigen::Vector3d(0, 0, 0)) << name;
    EXPECT_EQ(soup.faces[0][0], soup.faces[1][0]) << name;
    EXPECT_EQ(soup.faces[0][2], soup.faces[1][1]) << name;
  }
}

// OFF is whitespace separated: a face may go on over the next lines (CGAL reads one line).
TEST(ReadOff, FacesContinuedOnTheNextLinesAreJoined) {
  const PolygonSoup soup = read_polygon_soup(test::scratch_file(
      "continued.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1\n# comment\n2 3\n3 0 2 3\n"));
  ASSERT_EQ(soup.faces.size(), 2u);
  EXPECT_EQ(soup.faces[0],
            (std::vector<VertexId>{VertexId(0), VertexId(1), VertexId(2), VertexId(3)}));
  EXPECT_EQ(soup.faces[1], (std::vector<VertexId>{VertexId(0), VertexId(2), VertexId(3)}));
  EXPECT_EQ(soup.continued_faces, std::vector<FaceId>{FaceId(0)});
  EXPECT_EQ(soup.face_lines, (std::vector<std::int32_t>{7, 10}));
  EXPECT_EQ(soup.vertex_lines, (std::vector<std::int32_t>{3, 4, 5, 6}));
}

// write_polygon_soup and read_polygon_soup give back the same soup (OBJ with its corner
// normals; OFF and PLY positions and faces), bit for bit.
TEST(WriteSoup, EachFormatReadsBackTheSame) {
  const PolygonSoup cube = read_polygon_soup(test::corpus("generated/cubesphere_2.obj"));
  for (const char* name : {"out.obj", "out.off", "out.ply"}) {
    const std::filesystem::path path = test::scratch_file(name, "");
    write_polygon_soup(cube, path);
    const PolygonSoup back = read_polygon_soup(path);
    EXPECT_EQ(back.positions, cube.positions) << name;
    EXPECT_EQ(back.faces, cube.faces) << name;
    if (writes_normals(path)) {
      EXPECT_EQ(back.normals, cube.normals) << name;
      EXPECT_EQ(back.corner_normals, cube.corner_normals) << name;
    }
  }
}

TEST(WriteSoup, AMissingFolderOrAnotherFormatIsRefusedAndNothingIsWritten) {
  const PolygonSoup cube = read_polygon_soup(test::corpus("generated/cube.obj"));
  const std::filesystem::path missing = test::scratch_file("x", "").parent_path() / "no" / "a.obj";
  EXPECT_THROW(write_polygon_soup(cube, missing), InputError);
  EXPECT_FALSE(std::filesystem::exists(missing.parent_path()));
  const std::filesystem::path stl = test::scratch_file("x", "").parent_path() / "a.stl";
  EXPECT_THROW(write_polygon_soup(cube, stl), InputError);
  EXPECT_FALSE(std::filesystem::exists(stl));
}

}  // namespace
}  // namespace meshspline
