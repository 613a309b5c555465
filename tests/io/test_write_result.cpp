#include "io/write_result.hpp"

#include <gtest/gtest.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/output_file.hpp"
#include "io/patch_fixtures.hpp"
#include "io/read_result.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {
namespace {

namespace fs = std::filesystem;
using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("meshspline-write-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::vector<fs::path> folder_entries(const fs::path& folder) {
  std::vector<fs::path> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

SurfaceMesh read_ply(const fs::path& path, bool binary) {
  std::ifstream in(path, binary ? std::ios::binary : std::ios::in);
  SurfaceMesh mesh;
  std::string comments;
  EXPECT_TRUE(CGAL::IO::read_PLY(in, mesh, comments)) << path;
  EXPECT_NE(comments.find("method test-cube, from cube.obj, 6 patches"), std::string::npos)
      << comments;
  return mesh;
}

TEST(WriteResult, PlyBinaryAndAsciiReadBackWithCurvatureProperties) {
  const fs::path folder = fresh_folder("ply");
  const PatchSet cube = testing::pillowed_cube(3, 0.4);
  const Tessellation expected = tessellate(cube, {6, 0});
  for (bool ascii : {false, true}) {
    const fs::path path = folder / (ascii ? "ascii.ply" : "binary.ply");
    write_result(cube, path, {"cube.obj", {6, 0}, ascii});
    std::ifstream raw(path, std::ios::binary);
    std::string line;
    std::getline(raw, line);
    std::getline(raw, line);
    EXPECT_EQ(line, ascii ? "format ascii 1.0" : "format binary_little_endian 1.0");

    const SurfaceMesh mesh = read_ply(path, !ascii);
    ASSERT_EQ(mesh.number_of_vertices(), expected.positions.size());
    ASSERT_EQ(mesh.number_of_faces(), expected.triangles.size());
    EXPECT_TRUE(CGAL::is_closed(mesh));
    const auto [k1, has_k1] = mesh.property_map<SurfaceMesh::Vertex_index, float>("v:k1");
    const auto [k2, has_k2] = mesh.property_map<SurfaceMesh::Vertex_index, float>("v:k2");
    const auto [mean, has_mean] = mesh.property_map<SurfaceMesh::Vertex_index, float>("v:mean");
    const auto [gauss, has_gauss] = mesh.property_map<SurfaceMesh::Vertex_index, float>("v:gauss");
    ASSERT_TRUE(has_k1 && has_k2 && has_mean && has_gauss);
    const auto [normal, has_normal] =
        mesh.property_map<SurfaceMesh::Vertex_index, Kernel::Vector_3>("v:normal");
    ASSERT_TRUE(has_normal);
    for (const SurfaceMesh::Vertex_index v : mesh.vertices()) {
      const std::size_t k = v.idx();
      const Kernel::Point_3& p = mesh.point(v);
      EXPECT_EQ(Eigen::Vector3d(p.x(), p.y(), p.z()), expected.positions[k]);
      EXPECT_EQ(Eigen::Vector3d(normal[v].x(), normal[v].y(), normal[v].z()), expected.normals[k]);
      EXPECT_EQ(k1[v], static_cast<float>(expected.curvatures[k].k1));
      EXPECT_EQ(k2[v], static_cast<float>(expected.curvatures[k].k2));
      EXPECT_EQ(mean[v], static_cast<float>(expected.curvatures[k].mean));
      EXPECT_EQ(gauss[v], static_cast<float>(expected.curvatures[k].gauss));
    }
  }
  fs::remove_all(folder);
}

TEST(WriteResult, ObjReadsBackAsTheTessellation) {
  const fs::path folder = fresh_folder("obj");
  const PatchSet cube = testing::pillowed_cube(3, 0.4);
  write_result(cube, folder / "cube.obj", {"cube.obj", {0, 1e-3}, false});
  const Tessellation expected = tessellate(cube, {0, 1e-3});
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t>> faces;
  std::ifstream in(folder / "cube.obj");
  ASSERT_TRUE(CGAL::IO::read_OBJ(in, points, faces));
  ASSERT_EQ(points.size(), expected.positions.size());
  ASSERT_EQ(faces.size(), expected.triangles.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    EXPECT_EQ(Eigen::Vector3d(points[k].x(), points[k].y(), points[k].z()), expected.positions[k]);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(faces[f][c], static_cast<std::size_t>(expected.triangles[f][c]));
  fs::remove_all(folder);
}

TEST(WriteResult, NativeRoundTripThroughFiles) {
  const fs::path folder = fresh_folder("msp");
  const PatchSet sphere = testing::sphere_like_patch();
  for (const char* name : {"s.msp", "s.mspb"}) {
    write_result(sphere, folder / name, {"s.obj", {}, false});
    const PatchSet back = read_result(folder / name);
    ASSERT_EQ(back.patches.size(), 1u) << name;
    EXPECT_EQ(back.patches[0].surface.control_points(), sphere.patches[0].surface.control_points());
    EXPECT_EQ(back.patches[0].surface.knots_v(), sphere.patches[0].surface.knots_v());
  }
  fs::remove_all(folder);
}

TEST(WriteResult, UnknownExtensionListsTheSupportedOnes) {
  try {
    write_result(testing::sphere_like_patch(), "out.stl", {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write 'out.stl': unknown extension '.stl' (supported: .msp, .mspb, .step, "
              ".stp, .igs, .iges, .obj, .ply)");
  }
}

TEST(WriteResult, WriterFailingHalfWayLeavesNoFileAndKeepsAnOldOne) {
  const fs::path folder = fresh_folder("half-way");
  const fs::path path = folder / "out.ply";
  const auto fail_after_bytes = [](std::ostream& out) {
    out << std::string(100000, 'x');
    out.flush();
    throw InputError("writer failed half-way");
  };
  EXPECT_THROW(write_output_file(path, fail_after_bytes, true), InputError);
  EXPECT_TRUE(folder_entries(folder).empty());
  {
    std::ofstream old(path);
    old << "old contents";
  }
  EXPECT_THROW(write_output_file(path, fail_after_bytes, true), InputError);
  EXPECT_EQ(folder_entries(folder), std::vector<fs::path>{"out.ply"});
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "old contents");
  fs::remove_all(folder);
}

TEST(WriteResult, EveryFormatLeavesNothingWhenTheRenameFails) {
  const fs::path folder = fresh_folder("rename");
  const PatchSet cube = testing::pillowed_cube(3, 0.4);
  std::vector<fs::path> expected;
  for (const std::string& extension : supported_export_extensions()) {
    // An existing non-empty folder at the target: the whole file is written to the
    // temporary, then the rename fails.
    const fs::path target = folder / ("out" + extension);
    fs::create_directories(target / "keep");
    expected.push_back(target.filename());
    EXPECT_THROW(write_result(cube, target, {"cube.obj", {4, 0}, false}), InputError) << extension;
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(folder_entries(folder), expected);
  fs::remove_all(folder);
}

TEST(WriteResult, SameInputGivesSameBytesForMeshFormats) {
  const fs::path folder = fresh_folder("deterministic");
  const PatchSet cube = testing::pillowed_cube(5, 0.25);
  for (const char* name :
       {"a.ply", "b.ply", "a.obj", "b.obj", "a.msp", "b.msp", "a.mspb", "b.mspb"})
    write_result(cube, folder / name, {"cube.obj", {0, 1e-3}, false});
  const auto bytes = [&](const char* name) {
    std::ifstream in(folder / name, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  EXPECT_EQ(bytes("a.ply"), bytes("b.ply"));
  EXPECT_EQ(bytes("a.obj"), bytes("b.obj"));
  EXPECT_EQ(bytes("a.msp"), bytes("b.msp"));
  EXPECT_EQ(bytes("a.mspb"), bytes("b.mspb"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace meshspline::io
