#include "io/cad_exchange.hpp"

#include <gtest/gtest.h>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRep_Tool.hxx>
#include <Eigen/Geometry>
#include <Geom_BSplineSurface.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "analysis/patch_bounds.hpp"
#include "io/patch_fixtures.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("meshspline-cad-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TopoDS_Shape read_with_occt(const fs::path& path) {
  std::unique_ptr<XSControl_Reader> reader;
  if (path.extension() == ".step") {
    reader = std::make_unique<STEPControl_Reader>();
  } else {
    IGESControl_Controller::Init();
    reader = std::make_unique<IGESControl_Reader>();
  }
  EXPECT_EQ(reader->ReadFile(path.string().c_str()), IFSelect_RetDone);
  reader->TransferRoots();
  return reader->OneShape();
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum type) {
  int n = 0;
  for (TopExp_Explorer it(shape, type); it.More(); it.Next()) ++n;
  return n;
}

int free_edge_count(const TopoDS_Shape& shape) {
  ShapeAnalysis_FreeBounds bounds(shape, Standard_False, Standard_False);
  return count(bounds.GetClosedWires(), TopAbs_EDGE) + count(bounds.GetOpenWires(), TopAbs_EDGE);
}

// Largest distance between the file's surface and the patch at 1000 random parameters.
double max_deviation(const Handle(Geom_Surface) & surface, const BSplineSurface& patch,
                     std::mt19937& random) {
  std::uniform_real_distribution<double> u(patch.u_start(), patch.u_end());
  std::uniform_real_distribution<double> v(patch.v_start(), patch.v_end());
  double deviation = 0;
  for (int k = 0; k < 1000; ++k) {
    const double s = u(random), t = v(random);
    const gp_Pnt q = surface->Value(s, t);
    deviation =
        std::max(deviation, (patch.evaluate(s, t) - Eigen::Vector3d(q.X(), q.Y(), q.Z())).norm());
  }
  return deviation;
}

// Every face of the file is the exact surface of the patch with the same index.
void expect_exact_faces(const TopoDS_Shape& shape, const PatchSet& set) {
  const double tolerance = 1e-12 * analysis::control_point_diagonal(set);
  std::mt19937 random(7);
  std::size_t index = 0;
  for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next(), ++index) {
    ASSERT_LT(index, set.patches.size());
    const TopoDS_Face& face = TopoDS::Face(it.Current());
    EXPECT_EQ(face.Orientation(), TopAbs_FORWARD) << "face " << index;
    const Handle(Geom_BSplineSurface) surface =
        Handle(Geom_BSplineSurface)::DownCast(BRep_Tool::Surface(face));
    ASSERT_FALSE(surface.IsNull()) << "face " << index << " is not a B-spline surface";
    const BSplineSurface& patch = set.patches[index].surface;
    EXPECT_EQ(surface->UDegree(), patch.degree_u());
    EXPECT_EQ(surface->VDegree(), patch.degree_v());
    EXPECT_EQ(surface->NbUPoles(), patch.count_u());
    EXPECT_EQ(surface->NbVPoles(), patch.count_v());
    EXPECT_FALSE(surface->IsURational() || surface->IsVRational());
    EXPECT_LE(max_deviation(surface, patch, random), tolerance) << "face " << index;
  }
  EXPECT_EQ(index, set.patches.size());
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ClosedCubeExport : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(ClosedCubeExport, GivesAValidClosedSolidWithExactFaces) {
  const auto [degree, extension] = GetParam();
  const PatchSet cube = testing::pillowed_cube(degree, 0.4);
  const fs::path folder = fresh_folder("cube" + std::to_string(degree) + extension);
  const fs::path path = folder / ("cube" + extension);
  const CadHeader header{"pillow cube", "meshes/cube.obj"};
  if (extension == ".step")
    write_step(cube, path, header);
  else
    write_iges(cube, path, header);

  const TopoDS_Shape shape = read_with_occt(path);
  EXPECT_TRUE(BRepCheck_Analyzer(shape).IsValid());
  EXPECT_EQ(count(shape, TopAbs_FACE), 6);
  EXPECT_EQ(count(shape, TopAbs_SOLID), 1);
  EXPECT_EQ(count(shape, TopAbs_SHELL), 1);
  EXPECT_EQ(count(shape, TopAbs_EDGE), 24);  // 12 cube edges, each seen from its two faces
  EXPECT_EQ(free_edge_count(shape), 0);
  expect_exact_faces(shape, cube);

  const std::string text = file_text(path);
  EXPECT_NE(text.find("meshspline result, method test-cube, from meshes/cube.obj"),
            std::string::npos);
  EXPECT_NE(text.find("pillow cube"), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1)
      << "only the output file is left in the folder";
  fs::remove_all(folder);
}

INSTANTIATE_TEST_SUITE_P(DegreesAndFormats, ClosedCubeExport,
                         ::testing::Combine(::testing::Values(3, 5),
                                            ::testing::Values(".step", ".iges")));

TEST(CadExport, StepHeaderDeclaresAp214AndMillimetres) {
  const fs::path folder = fresh_folder("header");
  write_step(testing::sphere_like_patch(), folder / "s.step", {"sphere part", "s.obj"});
  const std::string text = file_text(folder / "s.step");
  EXPECT_NE(text.find("AUTOMOTIVE_DESIGN"), std::string::npos);
  EXPECT_NE(text.find("SI_UNIT(.MILLI.,.METRE.)"), std::string::npos);
  EXPECT_NE(text.find("FILE_NAME('s.step'"), std::string::npos);
  EXPECT_NE(text.find("PRODUCT('sphere part'"), std::string::npos);
  fs::remove_all(folder);
}

TEST(CadExport, IgesGlobalSectionDeclaresVersion53AndMillimetres) {
  const fs::path folder = fresh_folder("iges-header");
  write_iges(testing::sphere_like_patch(), folder / "s.igs", {"sphere part", "s.obj"});
  const std::string text = file_text(folder / "s.igs");
  EXPECT_NE(text.find("5Hs.igs"), std::string::npos) << "file name";
  EXPECT_NE(text.find("11Hsphere part"), std::string::npos) << "product id";
  EXPECT_NE(text.find("2HMM"), std::string::npos) << "unit name";
  EXPECT_NE(text.find(",11,"), std::string::npos) << "IGES version flag 11 = 5.3";
  fs::remove_all(folder);
}

TEST(CadExport, SourceDateEpochMakesTheBytesReproducible) {
  const fs::path folder = fresh_folder("epoch");
  const PatchSet cube = testing::pillowed_cube(3, 0.4);
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  for (const char* run : {"1", "2"}) {
    fs::create_directories(folder / run);
    write_step(cube, folder / run / "cube.step", {});
    write_iges(cube, folder / run / "cube.igs", {});
  }
  ::unsetenv("SOURCE_DATE_EPOCH");
  for (const char* name : {"cube.step", "cube.igs"})
    EXPECT_TRUE(file_text(folder / "1" / name) == file_text(folder / "2" / name)) << name;
  EXPECT_NE(file_text(folder / "1" / "cube.step").find("'2023-11-14T22:13:20'"), std::string::npos);
  EXPECT_NE(file_text(folder / "1" / "cube.igs").find("15H20231114.221320"), std::string::npos);
  fs::remove_all(folder);
}

TEST(CadExport, OpenPatchWithInteriorKnotsIsOneExactFace) {
  const PatchSet sphere = testing::sphere_like_patch();
  for (const std::string extension : {".step", ".iges"}) {
    const fs::path folder = fresh_folder("sphere" + extension);
    const fs::path path = folder / ("sphere" + extension);
    if (extension == ".step")
      write_step(sphere, path, {});
    else
      write_iges(sphere, path, {});
    const TopoDS_Shape shape = read_with_occt(path);
    EXPECT_TRUE(BRepCheck_Analyzer(shape).IsValid()) << extension;
    EXPECT_EQ(count(shape, TopAbs_FACE), 1) << extension;
    EXPECT_EQ(count(shape, TopAbs_SOLID), 0) << extension;
    EXPECT_EQ(free_edge_count(shape), 4) << extension;
    expect_exact_faces(shape, sphere);
    // The knot with multiplicity 2 survives.
    TopExp_Explorer it(shape, TopAbs_FACE);
    const Handle(Geom_BSplineSurface) s =
        Handle(Geom_BSplineSurface)::DownCast(BRep_Tool::Surface(TopoDS::Face(it.Current())));
    ASSERT_EQ(s->NbUKnots(), 3) << extension;
    EXPECT_EQ(s->UMultiplicity(2), 2) << extension;
    EXPECT_NEAR(s->UKnot(2), 3.5, 1e-15) << extension;
    fs::remove_all(folder);
  }
}

TEST(CadReadBack, ReadCadReturnsThePatchesWritten) {
  for (const std::string extension : {".step", ".stp", ".igs", ".iges"}) {
    const PatchSet cube = testing::pillowed_cube(3, 0.4);
    const fs::path folder = fresh_folder("read" + extension);
    const fs::path path = folder / ("cube" + extension);
    if (extension == ".step" || extension == ".stp")
      write_step(cube, path, {});
    else
      write_iges(cube, path, {});
    const PatchSet back = read_cad(path);
    ASSERT_EQ(back.patches.size(), cube.patches.size()) << extension;
    EXPECT_TRUE(back.adjacency.empty());
    std::mt19937 random(3);
    for (std::size_t i = 0; i < cube.patches.size(); ++i) {
      const BSplineSurface& a = cube.patches[i].surface;
      const BSplineSurface& b = back.patches[i].surface;
      ASSERT_EQ(b.degree_u(), a.degree_u());
      ASSERT_EQ(b.count_u(), a.count_u());
      ASSERT_EQ(b.count_v(), a.count_v());
      for (std::size_t k = 0; k < a.control_points().size(); ++k)
        EXPECT_LE((a.control_points()[k] - b.control_points()[k]).norm(), 1e-12 * 3.5)
            << extension << " patch " << i << " point " << k;
      EXPECT_EQ(b.knots_u(), a.knots_u());
    }
    fs::remove_all(folder);
  }
}

TEST(CadReadBack, ReversedFaceHasItsUDirectionFlipped) {
  const PatchSet sphere = testing::sphere_like_patch();
  const BSplineSurface& patch = sphere.patches[0].surface;
  // Write a reversed face with OpenCASCADE directly.
  const fs::path folder = fresh_folder("reversed");
  const fs::path path = folder / "reversed.step";
  {
    write_step(sphere, path, {});
    const TopoDS_Shape shape = read_with_occt(path);
    TopExp_Explorer it(shape, TopAbs_FACE);
    STEPControl_Writer writer;
    ASSERT_EQ(writer.Transfer(it.Current().Reversed(), STEPControl_AsIs), IFSelect_RetDone);
    ASSERT_EQ(writer.Write(path.string().c_str()), IFSelect_RetDone);
  }
  const PatchSet back = read_cad(path);
  ASSERT_EQ(back.patches.size(), 1u);
  const BSplineSurface& flipped = back.patches[0].surface;
  EXPECT_DOUBLE_EQ(flipped.u_start(), patch.u_start());
  EXPECT_DOUBLE_EQ(flipped.u_end(), patch.u_end());
  // S'(u, v) = S(a + b - u, v), so S'_u x S'_v = -(S_u x S_v) at the mirrored parameter.
  const double a = patch.u_start(), b = patch.u_end();
  for (double u : {2.0, 2.7, 3.5, 4.9})
    for (double v : {-1.0, -0.2, 0.4}) {
      EXPECT_LE((flipped.evaluate(u, v) - patch.evaluate(a + b - u, v)).norm(), 1e-12);
      const SurfacePartials d = flipped.derivatives(u, v, 1, 1);
      const SurfacePartials e = patch.derivatives(a + b - u, v, 1, 1);
      EXPECT_LE((d(1, 0).cross(d(0, 1)) + e(1, 0).cross(e(0, 1))).norm(), 1e-10);
    }
  fs::remove_all(folder);
}

// The records of an IGES file, each without its line end.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// read_cad's message for the file, or "" if it reads.
std::string read_cad_error(const fs::path& path) {
  try {
    read_cad(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Cut to any length, an IGES file is refused before OpenCASCADE's transfer (which crashed at
// 10 .. 75 % and read wrong geometry at 90 and 99 %), naming the last line of what is left.
TEST(CadReadBack, TruncatedIgesIsRefusedNamingItsLastLine) {
  const fs::path folder = fresh_folder("truncated-iges");
  const fs::path good = folder / "good.iges";
  write_iges(testing::pillowed_cube(3, 0.4), good, {});
  const std::string text = file_text(good);
  ASSERT_EQ(read_cad(good).patches.size(), 6u);
  for (int percent : {10, 25, 50, 75, 90, 99}) {
    const std::string cut = text.substr(0, text.size() * percent / 100);
    const fs::path path = folder / ("t" + std::to_string(percent) + ".iges");
    write_text(path, cut);
    const int last_line = 1 + static_cast<int>(std::count(cut.begin(), cut.end() - 1, '\n'));
    const std::string where = path.string() + ":" + std::to_string(last_line) + ": ";
    const std::string error = read_cad_error(path);
    EXPECT_EQ(error.rfind(where, 0), 0u) << percent << " %: " << error;
    const bool whole_records = lines_of(cut).back().size() == 80;
    EXPECT_NE(error.find(whole_records ? "without the Terminate (T) record"
                                       : "columns, an IGES record has 80"),
              std::string::npos)
        << percent << " %: " << error;
  }
  fs::remove_all(folder);
}

TEST(CadReadBack, IgesRecordStructureErrorsNameSectionAndLine) {
  const fs::path folder = fresh_folder("iges-records");
  const fs::path good = folder / "good.iges";
  write_iges(testing::pillowed_cube(3, 0.4), good, {});
  const std::vector<std::string> lines = lines_of(file_text(good));
  const auto first = [&](char section) {
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i][72] == section) return i;
    return lines.size();
  };
  const std::size_t d = first('D'), p = first('P'), t = lines.size() - 1;
  ASSERT_LT(d, p);
  ASSERT_EQ(lines[t][72], 'T');
  const auto error_of = [&](const std::vector<std::string>& changed) {
    const fs::path path = folder / "changed.iges";
    write_text(path, joined(changed));
    return read_cad_error(path);
  };
  const auto line = [&](std::size_t index) {
    return (folder / "changed.iges").string() + ":" + std::to_string(index + 1) + ": ";
  };

  std::vector<std::string> no_p_record = lines;  // one whole P record gone from the middle
  no_p_record.erase(no_p_record.begin() + static_cast<long>((p + t) / 2));
  const std::size_t p_records = t - p;
  EXPECT_EQ(error_of(no_p_record),
            line(t - 1) + "the Terminate record counts " + std::to_string(p_records) +
                " Parameter Data (P) records, the file has " + std::to_string(p_records - 1) +
                " (a truncated or damaged file)");

  std::vector<std::string> odd_d = lines;  // one D record gone, the T record made to agree
  odd_d.erase(odd_d.begin() + static_cast<long>(d));
  char count[9];
  std::snprintf(count, sizeof count, "D%7zu", p - d - 1);
  odd_d.back().replace(16, 8, count);
  EXPECT_EQ(error_of(odd_d), line(t - 1) + "the Directory Entry (D) section has " +
                                 std::to_string(p - d - 1) +
                                 " records, an odd number: each entity has two");

  std::vector<std::string> out_of_order = lines;  // a G record moved into the D section
  std::rotate(out_of_order.begin() + static_cast<long>(d - 1),
              out_of_order.begin() + static_cast<long>(d),
              out_of_order.begin() + static_cast<long>(d + 1));
  EXPECT_EQ(error_of(out_of_order),
            line(d) +
                "a Global record after the Directory Entry section (the sections come in "
                "the order S, G, D, P, T)");

  std::vector<std::string> short_record = lines;  // one character of the first P record lost
  short_record[p].erase(10, 1);
  EXPECT_EQ(error_of(short_record),
            line(p) +
                "a record of the Parameter Data section has 79 columns, an IGES record "
                "has 80 (a truncated or damaged file)");

  std::vector<std::string> after_end = lines;
  after_end.push_back(lines[p]);
  EXPECT_EQ(error_of(after_end), line(t + 1) + "a record after the Terminate (T) record");

  // A parameter record naming an entry that does not exist (found by scripts/mutation-fuzz:
  // OpenCASCADE's reader crashed), and an entry pointing past the parameter records.
  std::vector<std::string> stray = lines;
  const std::string owner = stray[p + 1].substr(64, 8);
  stray[p + 1].replace(64, 8, "    4001");
  EXPECT_EQ(error_of(stray), line(p + 1) +
                                 "the parameter record names directory entry 4001, "
                                 "but it belongs to entry " +
                                 std::to_string(std::stoi(owner)) + " (a damaged file)");
  std::vector<std::string> past = lines;
  past[d].replace(8, 8, "   99999");
  EXPECT_EQ(error_of(past), line(d) +
                                "directory entry 1 points to parameter records that are "
                                "not in the file (a damaged file)");

  // Line ends CR LF and a blank line after the T record are accepted.
  std::string crlf;
  for (const std::string& record : lines) crlf += record + "\r\n";
  write_text(folder / "crlf.iges", crlf + "\r\n");
  EXPECT_EQ(read_cad(folder / "crlf.iges").patches.size(), 6u);
  fs::remove_all(folder);
}

// OpenCASCADE's reason went to stdout, in colour, and the error said only "cannot read".
TEST(CadReadBack, TruncatedStepNamesItsLastLineAndTheReasonOnlyInTheError) {
  const fs::path folder = fresh_folder("truncated-step");
  write_step(testing::pillowed_cube(3, 0.4), folder / "good.step", {});
  const std::string text = file_text(folder / "good.step");
  for (int percent : {10, 50, 90}) {
    const std::string cut = text.substr(0, text.size() * percent / 100);
    const fs::path path = folder / ("s" + std::to_string(percent) + ".step");
    write_text(path, cut);
    const long long lines = std::count(cut.begin(), cut.end(), '\n') + (cut.back() != '\n');
    ::testing::internal::CaptureStdout();
    const std::string error = read_cad_error(path);
    EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
    EXPECT_EQ(error.rfind(path.string() + ":" + std::to_string(lines) +
                              ": cannot read STEP: Incorrect syntax: unexpected ",
                          0),
              0u)
        << percent << " %: " << error;
  }
  fs::remove_all(folder);
}

// Each entity type of a STEP file misspelled in turn (CARTESIAN_POINT -> CARTESIAN_POINTX):
// OpenCASCADE loads the entity as an unknown one and transferred the entities referring to it
// with a null part, which crashed (found by scripts/mutation-fuzz). Now the file is refused,
// naming the entity that refers to it, or reads whole where nothing geometric refers to it.
TEST(CadReadBack, StepWithAMisspelledEntityTypeIsRefusedOrReadWhole) {
  const fs::path folder = fresh_folder("misspelled-step");
  write_step(testing::pillowed_cube(3, 0.4), folder / "good.step", {});
  const std::string text = file_text(folder / "good.step");
  std::set<std::string> types;
  for (std::size_t at = text.find("= "); at != std::string::npos; at = text.find("= ", at + 1)) {
    const std::size_t open = text.find('(', at);
    const std::string type = text.substr(at + 2, open - at - 2);
    if (!type.empty() &&
        type.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ_0123456789") == std::string::npos)
      types.insert(type);
  }
  ASSERT_TRUE(types.contains("CARTESIAN_POINT"));
  ASSERT_TRUE(types.contains("B_SPLINE_SURFACE_WITH_KNOTS"));
  int refused = 0;
  for (const std::string& type : types) {
    std::string changed = text;
    const std::size_t at = changed.find("= " + type + "(");
    changed.insert(at + 2 + type.size(), "X");
    const fs::path path = folder / "changed.step";
    write_text(path, changed);
    const std::string error = read_cad_error(path);
    if (error.empty()) {
      EXPECT_EQ(read_cad(path).patches.size(), 6u) << type;
      continue;
    }
    ++refused;
    EXPECT_NE(error.find(path.string()), std::string::npos) << type << ": " << error;
    if (type == "CARTESIAN_POINT") {
      EXPECT_NE(error.find(": cannot read STEP: entity #"), std::string::npos) << error;
    }
  }
  EXPECT_GT(refused, 20) << types.size() << " types";
  fs::remove_all(folder);
}

TEST(CadExport, FailureLeavesNoFileBehind) {
  const PatchSet cube = testing::pillowed_cube(3, 0.4);
  const fs::path folder = fresh_folder("failure");
  // The target is an existing non-empty folder: writing the temporary succeeds, the rename
  // into place fails half-way through the export.
  const fs::path blocked = folder / "out.step";
  fs::create_directories(blocked / "keep");
  EXPECT_THROW(write_step(cube, blocked, {}), InputError);
  const fs::path blocked_iges = folder / "out.iges";
  fs::create_directories(blocked_iges / "keep");
  EXPECT_THROW(write_iges(cube, blocked_iges, {}), InputError);
  // A folder that does not exist: the temporary cannot be created.
  EXPECT_THROW(write_step(cube, folder / "missing" / "out.step", {}), InputError);
  EXPECT_THROW(write_iges(cube, folder / "missing" / "out.igs", {}), InputError);
  std::vector<fs::path> left;
  for (const auto& entry : fs::directory_iterator(folder)) left.push_back(entry.path().filename());
  EXPECT_EQ(left.size(), 2u) << "only the two blocking folders remain";
  fs::remove_all(folder);
}

TEST(CadExport, SurfaceOpenCascadeRefusesIsANamedError) {
  // A C^-1 break (interior knot of multiplicity degree + 1) is a valid B-spline here but not
  // in OpenCASCADE.
  PatchSet set;
  Patch patch;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) points.emplace_back(i, j, i * j);
  patch.surface = BSplineSurface(1, 1, {0, 0, 1, 1, 2, 2}, {0, 0, 1, 1}, 4, 2, points);
  set.patches = {testing::sphere_like_patch().patches[0], patch};
  const fs::path folder = fresh_folder("refused");
  try {
    write_step(set, folder / "x.step", {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("patch 1: OpenCASCADE refuses the surface", 0), 0u)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(folder));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace meshspline::io
