// meshspline info on the corpus and on readable but broken meshes: the JSON report's keys and
// values. Expected counts come from an independent Python count of the OBJ text (see
// tests/mesh/test_corpus_counts.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace meshspline {
namespace {

const std::string kData = MESHSPLINE_TEST_DATA;

nlohmann::json info_json(const std::string& mesh, const std::string& extra = "") {
  const std::string json = (test::cli_scratch_dir() / "report.json").string();
  const test::CliResult r =
      test::run_cli("info '" + kData + "/" + mesh + "' --json '" + json + "' " + extra);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return nlohmann::json::parse(test::slurp(json));
}

TEST(CliInfo, JsonHasTheRequiredKeys) {
  const nlohmann::json j = info_json("corpus/generated/cube.obj");
  for (const char* key : {"vertices", "faces", "edges", "boundary_loops", "closed", "manifold",
                          "oriented", "euler", "genus", "face_sizes", "valence_min", "valence_max",
                          "degenerate_faces", "duplicate_vertices"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(CliInfo, CubeCounts) {
  const nlohmann::json j = info_json("corpus/generated/cube.obj");
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["faces"], 6);
  EXPECT_EQ(j["edges"], 12);
  EXPECT_EQ(j["boundary_loops"], 0);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["manifold"], true);
  EXPECT_EQ(j["oriented"], true);
  EXPECT_EQ(j["euler"], 2);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["face_sizes"], nlohmann::json({{"4", 6}}));
  EXPECT_EQ(j["valence_min"], 3);
  EXPECT_EQ(j["valence_max"], 3);
  EXPECT_EQ(j["degenerate_faces"], 0);
  EXPECT_EQ(j["duplicate_vertices"], 0);
  EXPECT_EQ(j["polymesh"], true);
  EXPECT_EQ(j["normals"]["source"], "file");
}

TEST(CliInfo, GenusOfTheTori) {
  EXPECT_EQ(info_json("corpus/generated/torus_6x4.obj")["genus"], 1);
  EXPECT_EQ(info_json("corpus/real/catmark_torus.obj")["genus"], 1);
  EXPECT_EQ(info_json("corpus/real/catmark_toroidal_tet.obj")["genus"], 3);
}

TEST(CliInfo, OpenMeshHasBoundaryAndNoGenus) {
  const nlohmann::json j = info_json("corpus/real/cube_fholes.obj");
  EXPECT_EQ(j["vertices"], 337);
  EXPECT_EQ(j["vertices_in_file"], 386);
  EXPECT_EQ(j["isolated_vertices"], 49);
  EXPECT_EQ(j["faces"], 320);
  EXPECT_EQ(j["edges"], 656);
  EXPECT_EQ(j["boundary_edges"], 32);
  EXPECT_EQ(j["boundary_loops"], 1);
  EXPECT_EQ(j["closed"], false);
  EXPECT_TRUE(j["genus"].is_null());
}

TEST(CliInfo, MixedFaceSizes) {
  const nlohmann::json j = info_json("corpus/generated/cutcube.obj");
  EXPECT_EQ(j["face_sizes"], nlohmann::json({{"3", 1}, {"4", 3}, {"5", 3}}));
  EXPECT_EQ(j["euler"], 2);
}

// Readable but broken: reported (exit 0), with the offending elements listed.
TEST(CliInfo, ReportsNonManifoldEdge) {
  const nlohmann::json j = info_json("bad/nonmanifold_edge.obj");
  EXPECT_EQ(j["manifold"], false);
  EXPECT_EQ(j["nonmanifold_edges"], 1);
  EXPECT_EQ(j["details"]["nonmanifold_edges"][0]["faces"], nlohmann::json({0, 1, 2}));
  EXPECT_EQ(j["polymesh"], false);
  EXPECT_TRUE(j["genus"].is_null());
}

TEST(CliInfo, ReportsInconsistentOrientation) {
  const nlohmann::json j = info_json("bad/inconsistent_orientation.obj");
  EXPECT_EQ(j["oriented"], false);
  EXPECT_EQ(j["orientable"], true);
  EXPECT_EQ(j["details"]["orientation_conflicts"][0]["faces"], nlohmann::json({0, 1}));
}

TEST(CliInfo, ReportsDuplicatesAndDegenerateFaces) {
  EXPECT_EQ(info_json("bad/duplicate_vertices.obj")["duplicate_vertices"], 1);
  const nlohmann::json j = info_json("bad/degenerate_faces.obj");
  EXPECT_EQ(j["degenerate_faces"], 2);
  EXPECT_EQ(j["details"]["degenerate_faces"][0]["reason"], "zero area");
  EXPECT_EQ(j["details"]["degenerate_faces"][1]["reason"], "repeated vertex");
}

TEST(CliInfo, RepairReportsEachChange) {
  const nlohmann::json j = info_json("bad/inconsistent_orientation.obj", "--repair");
  EXPECT_EQ(j["oriented"], true);
  EXPECT_EQ(j["polymesh"], true);
  ASSERT_EQ(j["repairs"].size(), 1u);
  EXPECT_EQ(j["repairs"][0], "reversed 1 faces to agree with their neighbours");
}

TEST(CliInfo, HumanSummaryOnStdout) {
  const test::CliResult r =
      test::run_cli("info '" + kData + "/corpus/real/catmark_toroidal_tet.obj'");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("20 vertices (20 in file), 24 faces, 48 edges"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("closed, manifold, oriented; euler -4, genus 3"), std::string::npos)
      << r.out;
}

// info on a file written here with these bytes: exit 0, the human summary and the JSON report.
struct InfoOn {
  test::CliResult run;
  nlohmann::json json;
};

InfoOn info_on(const std::string& name, const std::string& bytes) {
  const std::filesystem::path dir = test::cli_scratch_dir();
  std::ofstream(dir / name, std::ios::binary) << bytes;
  const std::string json = (dir / "report.json").string();
  InfoOn info{test::run_cli("info '" + (dir / name).string() + "' --json '" + json + "'"), {}};
  EXPECT_EQ(info.run.status, 0) << info.run.err;
  if (info.run.status == 0) info.json = nlohmann::json::parse(test::slurp(json));
  return info;
}

// Every defect that the file can still be read with is reported (exit 0), counted, the first
// few named with their file lines.
TEST(CliInfo, ReportsFaceCornersNamingNormalsTheFileLacks) {
  const InfoOn info = info_on("dangling.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//2 3//3\n");
  EXPECT_EQ(info.json["dangling_normal_corners"], 3);
  EXPECT_NE(info.run.out.find("normals: 3 face corners name a normal the file does not define"),
            std::string::npos)
      << info.run.out;
  EXPECT_NE(info.run.out.find("dangling.obj:4: face corner 1 refers to normal 1, but 0 normals "
                              "are defined"),
            std::string::npos)
      << info.run.out;
}

TEST(CliInfo, ReportsOffFacesContinuedOnTheNextLine) {
  const InfoOn info =
      info_on("continued.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1\n2 3\n3 0 2 3\n");
  EXPECT_EQ(info.json["faces"], 2);
  EXPECT_EQ(info.json["continued_faces"], 1);
  EXPECT_EQ(info.json["details"]["continued_faces"][0], nlohmann::json({{"face", 0}, {"line", 7}}));
  EXPECT_NE(info.run.out.find("faces continued on the next line: face 0 (line 7)"),
            std::string::npos)
      << info.run.out;
}

// Two quads back to back (the second from another corner): closed, each of the 4 vertices has
// 2 edges, and the faces are a face and its back.
TEST(CliInfo, ReportsValenceTwoVerticesInsideAndFacesBackToBack) {
  const InfoOn info =
      info_on("pillow.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 2 1 4 3\n");
  EXPECT_EQ(info.json["closed"], true);
  EXPECT_EQ(info.json["interior_valence2_vertices"], 4);
  EXPECT_EQ(info.json["details"]["interior_valence2_vertices"][0],
            nlohmann::json({{"vertex", 0}, {"line", 1}}));
  EXPECT_NE(info.run.out.find("valence-2 vertices inside: vertex 0 (line 1), vertex 1 (line 2)"),
            std::string::npos)
      << info.run.out;
  EXPECT_EQ(info.json["back_to_back_faces"], 1);
  EXPECT_EQ(info.json["details"]["back_to_back_faces"][0], nlohmann::json({{"faces", {0, 1}}}));
  EXPECT_NE(info.run.out.find("back-to-back faces: face 0 (line 5) and face 1 (line 6)"),
            std::string::npos)
      << info.run.out;
  // The same corners in the same order are a duplicated face, not a back.
  EXPECT_EQ(info_on("twice.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 2 3 4 1\n")
                .json["back_to_back_faces"],
            0);
}

// Spot's control cage (Keenan Crane) has two bow-tie quads at the tips of its horns.
TEST(CliInfo, ReportsReflexCorners) {
  const nlohmann::json j = info_json("../../corpus/real/spot_control_mesh.obj");
  EXPECT_EQ(j["reflex_corners"], 14);
  EXPECT_EQ(j["details"]["reflex_corners"][1], nlohmann::json({{"face", 60}, {"vertex", 88}}));
  EXPECT_EQ(info_json("../../corpus/real/spot_quadrangulated.obj")["reflex_corners"], 0);
}

TEST(CliInfo, NamesTheFirstBoundaryEdgesAndTheDefectsWithTheirLines) {
  const nlohmann::json open = info_json("corpus/real/cube_fholes.obj");
  EXPECT_EQ(open["details"]["boundary_edges"].size(), 10u);
  const test::CliResult degenerate = test::run_cli("info '" + kData + "/bad/degenerate_faces.obj'");
  EXPECT_EQ(degenerate.status, 0);
  EXPECT_NE(degenerate.out.find("degenerate faces: face 2 (line 15) has zero area, face 3 (line "
                                "16) repeats a vertex"),
            std::string::npos)
      << degenerate.out;
  const nlohmann::json fan = info_json("bad/nonmanifold_vertex.obj");
  EXPECT_EQ(fan["manifold"], false);
  EXPECT_GE(fan["nonmanifold_vertices"], 1);
}

}  // namespace
}  // namespace meshspline
