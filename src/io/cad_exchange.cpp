// OCC_CATCH_SIGNALS turns a signal inside OpenCASCADE into an exception only with this defined
// (OpenCASCADE's CMake config defines it for RelWithDebInfo builds alone).
#ifndef OCC_CONVERT_SIGNALS
#define OCC_CONVERT_SIGNALS
#endif
#include "io/cad_exchange.hpp"

#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <IGESData_IGESWriter.hxx>
#include <IGESSelect_WorkLibrary.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Interface_FloatWriter.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>
#include <StepBasic_Product.hxx>
#include <StepData_Protocol.hxx>
#include <StepData_StepModel.hxx>
#include <StepData_StepWriter.hxx>
#include <TColStd_HSequenceOfHAsciiString.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <XSControl_Reader.hxx>
#include <XSControl_WorkSession.hxx>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>
#include <string_view>

#include "analysis/patch_bounds.hpp"
#include "io/occt_signal_guard.hpp"
#include "io/output_file.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {

namespace {

constexpr const char* kOriginatingSystem = "meshspline 0.1.0";

Handle(TCollection_HAsciiString) ascii(const std::string& text) {
  return new TCollection_HAsciiString(text.c_str());
}

std::string description(const PatchSet& set, const CadHeader& header) {
  return "meshspline result, method " + set.method + ", from " + header.source;
}

// A knot vector as OpenCASCADE stores it: distinct values and their multiplicities.
struct DistinctKnots {
  TColStd_Array1OfReal values;
  TColStd_Array1OfInteger multiplicities;
};

DistinctKnots distinct_knots(const std::vector<double>& knots) {
  std::vector<double> values;
  std::vector<int> multiplicities;
  for (double t : knots) {
    if (!values.empty() && values.back() == t) {
      ++multiplicities.back();
    } else {
      values.push_back(t);
      multiplicities.push_back(1);
    }
  }
  const int n = static_cast<int>(values.size());
  DistinctKnots result{TColStd_Array1OfReal(1, n), TColStd_Array1OfInteger(1, n)};
  for (int k = 0; k < n; ++k) {
    result.values.SetValue(k + 1, values[k]);
    result.multiplicities.SetValue(k + 1, multiplicities[k]);
  }
  return result;
}

Handle(Geom_BSplineSurface) to_occt(const BSplineSurface& s) {
  TColgp_Array2OfPnt poles(1, s.count_u(), 1, s.count_v());
  for (int i = 0; i < s.count_u(); ++i)
    for (int j = 0; j < s.count_v(); ++j) {
      const Eigen::Vector3d& p = s.control_point(i, j);
      poles.SetValue(i + 1, j + 1, gp_Pnt(p.x(), p.y(), p.z()));
    }
  const DistinctKnots u = distinct_knots(s.knots_u());
  const DistinctKnots v = distinct_knots(s.knots_v());
  return new Geom_BSplineSurface(poles, u.values, v.values, u.multiplicities, v.multiplicities,
                                 s.degree_u(), s.degree_v());
}

// One face per patch, sewn; a closed shell becomes an outward-oriented solid. Sewing returns
// the faces in an order of its own, so a single shell is rebuilt with face i = patch i (the
// read-back relies on it); several disconnected shells stay as sewing gives them.
TopoDS_Shape build_shape(const PatchSet& set) {
  if (set.patches.empty()) throw InputError("cannot export a result without patches");
  BRepBuilderAPI_Sewing sewing(kSewingTolerance * analysis::control_point_diagonal(set));
  std::vector<TopoDS_Face> faces;
  for (std::size_t i = 0; i < set.patches.size(); ++i) {
    try {
      BRepBuilderAPI_MakeFace face(to_occt(set.patches[i].surface), Precision::Confusion());
      if (!face.IsDone()) throw InputError("face construction failed");
      faces.push_back(face.Face());
      sewing.Add(faces.back());
    } catch (const Standard_Failure& e) {
      throw InputError("patch " + std::to_string(i) +
                       ": OpenCASCADE refuses the surface: " + e.GetMessageString());
    }
  }
  sewing.Perform();
  const TopoDS_Shape sewn = sewing.SewedShape();
  if (sewn.ShapeType() != TopAbs_SHELL) return sewn;
  TopoDS_Shell shell;
  BRep_Builder builder;
  builder.MakeShell(shell);
  for (const TopoDS_Face& face : faces) builder.Add(shell, sewing.Modified(face));
  if (!BRep_Tool::IsClosed(shell)) return shell;
  shell.Closed(Standard_True);
  BRepBuilderAPI_MakeSolid make_solid(shell);
  TopoDS_Solid solid = make_solid.Solid();
  BRepLib::OrientClosedSolid(solid);
  return solid;
}

// Keeps OpenCASCADE's transfer statistics off the CLI's stdout; failures are reported by
// return status.
void silence_messages() {
  for (const Handle(Message_Printer) & printer : Message::DefaultMessenger()->Printers())
    printer->SetTraceLevel(Message_Fail);
}

// Reals with 17 significant digits, enough to give back the same double (the writers'
// defaults keep 9 to 13). Zero suppression stays off: OpenCASCADE 7.6 drops the exponent of
// a 17-digit mantissa when it suppresses zeros.
void set_round_trip_format(Interface_FloatWriter& writer) {
  writer.SetFormat("%.16E");
  writer.SetZeroSuppress(Standard_False);
}

// The time written into the headers: SOURCE_DATE_EPOCH (seconds since 1970, the
// reproducible-builds convention) when set, so that exports can be byte-identical; else now.
std::string header_time(const char* format) {
  std::time_t t = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    t = static_cast<std::time_t>(std::strtoll(epoch, &end, 10));
    if (end == epoch || *end != '\0')
      throw InputError(std::string("SOURCE_DATE_EPOCH='") + epoch + "' is not a number of seconds");
  }
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, format, &utc);
  return text;
}

void set_static(const char* name, const std::string& value) {
  if (!Interface_Static::SetCVal(name, value.c_str()))
    throw std::logic_error(std::string("OpenCASCADE parameter ") + name + " is not defined");
}

BSplineSurface from_occt(const Handle(Geom_BSplineSurface) & occt, bool reversed,
                         const std::string& where) {
  if (occt->IsURational() || occt->IsVRational())
    throw InputError(where +
                     " is a rational B-spline surface; only non-rational patches can "
                     "be checked");
  Handle(Geom_BSplineSurface) s = occt;
  if (s->IsUPeriodic() || s->IsVPeriodic()) {
    s = Handle(Geom_BSplineSurface)::DownCast(occt->Copy());
    if (s->IsUPeriodic()) s->SetUNotPeriodic();
    if (s->IsVPeriodic()) s->SetVNotPeriodic();
  }
  const int count_u = s->NbUPoles(), count_v = s->NbVPoles();
  TColStd_Array1OfReal flat_u(1, count_u + s->UDegree() + 1);
  TColStd_Array1OfReal flat_v(1, count_v + s->VDegree() + 1);
  s->UKnotSequence(flat_u);
  s->VKnotSequence(flat_v);
  std::vector<double> knots_u(flat_u.begin(), flat_u.end());
  std::vector<double> knots_v(flat_v.begin(), flat_v.end());
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(count_u * count_v));
  for (int i = 0; i < count_u; ++i)
    for (int j = 0; j < count_v; ++j) {
      const gp_Pnt& p = s->Pole(reversed ? count_u - i : i + 1, j + 1);
      points.emplace_back(p.X(), p.Y(), p.Z());
    }
  if (reversed) {
    // u -> a + b - u over the domain [a, b] flips S_u and so the normal S_u x S_v.
    const double a = knots_u.front(), b = knots_u.back();
    std::vector<double> flipped(knots_u.rbegin(), knots_u.rend());
    for (double& t : flipped) t = (t == a || t == b) ? (t == a ? b : a) : a + b - t;
    knots_u = std::move(flipped);
  }
  try {
    return BSplineSurface(s->UDegree(), s->VDegree(), std::move(knots_u), std::move(knots_v),
                          count_u, count_v, std::move(points));
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

// Collects what OpenCASCADE reports at the gravity Fail, instead of the default printers
// (which write to stdout, in colour), for as long as it lives.
class CollectedFailures {
 public:
  CollectedFailures()
      : messenger_(Message::DefaultMessenger()),
        saved_(messenger_->Printers()),
        collector_(new Collector) {
    messenger_->ChangePrinters().Clear();
    messenger_->AddPrinter(collector_);
  }
  ~CollectedFailures() { messenger_->ChangePrinters() = saved_; }
  CollectedFailures(const CollectedFailures&) = delete;
  CollectedFailures& operator=(const CollectedFailures&) = delete;

  // The messages, each without its "****" frame, joined by "; ".
  const std::string& text() const { return collector_->text; }

 private:
  class Collector : public Message_Printer {
   public:
    mutable std::string text;

   protected:
    void send(const TCollection_AsciiString& message,
              const Message_Gravity gravity) const override {
      if (gravity < Message_Fail) return;
      std::string line = message.ToCString();
      const auto frame = [](char c) { return c == '*' || c == ' ' || c == '\n'; };
      while (!line.empty() && frame(line.back())) line.pop_back();
      line.erase(0, std::find_if_not(line.begin(), line.end(), frame) - line.begin());
      text += (text.empty() ? "" : "; ") + line;
    }
  };

  Handle(Message_Messenger) messenger_;
  Message_SequenceOfPrinters saved_;
  Handle(Collector) collector_;
};

// The number of lines of a text file, a last line without its line end included (at least 1).
long long line_count(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  long long lines = 0;
  char last = '\n';
  for (char c; in.get(c); last = c) lines += c == '\n';
  return std::max(1LL, lines + (last != '\n'));
}

// "<file>:<line>: cannot read <format>: <reason>" from a failure reported as "... Line <n>:
// <reason>" (StepFile's), else the file and what OpenCASCADE said. StepFile counts one line
// past the end of the file at an unexpected end, so the line is at most the file's last.
std::string reader_failure(const std::filesystem::path& path, const char* format,
                           const std::string& reported) {
  const std::size_t at = reported.find("Line ");
  if (at != std::string::npos) {
    const std::size_t digits = at + 5, end = reported.find(": ", digits);
    if (end != std::string::npos && end > digits && end - digits < 12 &&
        reported.find_first_not_of("0123456789", digits) == end) {
      const long long line =
          std::min(std::stoll(reported.substr(digits, end - digits)), line_count(path));
      return path.string() + ":" + std::to_string(line) + ": cannot read " + format + ": " +
             reported.substr(end + 2);
    }
  }
  return "OpenCASCADE cannot read '" + path.string() + "'" +
         (reported.empty() ? "" : ": " + reported);
}

[[noreturn]] void fail_at_line(const std::filesystem::path& path, int line,
                               const std::string& what) {
  throw InputError(path.string() + ":" + std::to_string(line) + ": " + what);
}

constexpr std::string_view kIgesSections = "SGDPT";

// The section of a record that is not 80 columns long, read while in section `current`: the
// next one if the record still ends in its letter and sequence number, else `current`.
std::size_t damaged_section(const std::string& record, std::size_t current) {
  if (record.size() < 8 || current + 1 >= kIgesSections.size()) return current;
  const std::string_view number = std::string_view(record).substr(record.size() - 7);
  const bool numbered =
      number.find_first_not_of(" 0123456789") == std::string_view::npos && number.back() != ' ';
  return numbered && record[record.size() - 8] == kIgesSections[current + 1] ? current + 1
                                                                             : current;
}

// A number in a fixed field of an IGES record: 0 where it is blank (the default of IGES 5.3
// Sec. 2.2.4.4), -1 where it holds anything else.
long long record_field(const std::string& field) {
  if (field.find_first_not_of(' ') == std::string::npos) return 0;
  std::istringstream in(field);
  long long value = -1;
  if (!(in >> value) || !(in >> std::ws).eof()) return -1;
  return value;
}

// The record structure of an IGES file (IGES 5.3 Sec. 2.1): 80-column records, the section
// letter in column 73, the sections Start, Global, Directory Entry (two records per entity),
// Parameter Data and one Terminate record, in that order; the Terminate record counts the
// records of the others. OpenCASCADE's reader does not check it and crashes on some truncated
// files, so read_cad checks it first. Throws InputError "<file>:<line>: ...".
void check_iges_records(const std::filesystem::path& path) {
  constexpr std::array<const char*, 5> kNames = {"Start", "Global", "Directory Entry",
                                                 "Parameter Data", "Terminate"};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open '" + path.string() + "' for reading");
  std::array<int, 5> records{};
  std::size_t section = 0;
  std::string record, terminate;
  std::vector<std::string> directory;      // the D records
  std::vector<long long> parameter_owner;  // per P record, the entry columns 65-72 name
  int line = 0, terminate_line = 0;
  while (std::getline(in, record)) {
    ++line;
    if (!record.empty() && record.back() == '\r') record.pop_back();
    if (records[4] > 0) {
      if (record.find_first_not_of(' ') == std::string::npos) continue;
      fail_at_line(path, line, "a record after the Terminate (T) record");
    }
    if (record.size() != 80)
      fail_at_line(path, line,
                   std::string("a record of the ") + kNames[damaged_section(record, section)] +
                       " section has " + std::to_string(record.size()) +
                       " columns, an IGES record has 80 (a truncated or damaged file)");
    const std::size_t letter = kIgesSections.find(record[72]);
    if (letter == std::string_view::npos)
      fail_at_line(path, line,
                   std::string("column 73 holds '") + record[72] +
                       "', not a section letter (S, G, D, P or T)");
    if (letter < section)
      fail_at_line(path, line,
                   std::string("a ") + kNames[letter] + " record after the " + kNames[section] +
                       " section (the sections come in the order S, G, D, P, T)");
    section = letter;
    ++records[letter];
    if (letter == 2) directory.push_back(record);
    if (letter == 3) parameter_owner.push_back(record_field(record.substr(64, 8)));
    if (letter == 4) terminate = record, terminate_line = line;
  }
  if (line == 0) throw InputError(path.string() + ": the file is empty");
  if (records[4] == 0)
    fail_at_line(path, line,
                 std::string("the file ends in the ") + kNames[section] +
                     " section, without the Terminate (T) record (a truncated file)");
  for (std::size_t s = 0; s < 4; ++s) {
    const std::string field = terminate.substr(8 * s, 8);
    int declared = -1;
    std::istringstream count(field.substr(1));
    if (field[0] != kIgesSections[s] || !(count >> declared) || !(count >> std::ws).eof())
      fail_at_line(path, terminate_line,
                   "the Terminate record's field " + std::to_string(s + 1) + " '" + field +
                       "' is not '" + kIgesSections[s] + "' and a record count");
    if (declared != records[s])
      fail_at_line(path, terminate_line,
                   "the Terminate record counts " + std::to_string(declared) + " " + kNames[s] +
                       " (" + kIgesSections[s] + ") records, the file has " +
                       std::to_string(records[s]) + " (a truncated or damaged file)");
  }
  if (records[2] % 2 != 0)
    fail_at_line(path, terminate_line,
                 "the Directory Entry (D) section has " + std::to_string(records[2]) +
                     " records, an odd number: each entity has two");
  // Each entry's parameter records (from field 2 of its first record, as many as field 14 of its
  // second says) name it back in columns 65-72; OpenCASCADE's reader crashed on a record naming
  // an entry that does not exist.
  const int first_d_line = records[0] + records[1] + 1;
  const int first_p_line = first_d_line + records[2];
  for (std::size_t e = 0; e + 1 < directory.size(); e += 2) {
    const long long entry = static_cast<long long>(e) + 1;
    const long long start = record_field(directory[e].substr(8, 8));
    const long long count = record_field(directory[e + 1].substr(24, 8));
    if (count == 0) continue;  // an entity without parameters
    if (start < 1 || count < 0 || start + count - 1 > records[3])
      fail_at_line(path, first_d_line + static_cast<int>(e),
                   "directory entry " + std::to_string(entry) +
                       " points to parameter records that are not in the file (a damaged file)");
    for (long long k = start; k < start + count; ++k) {
      if (parameter_owner[k - 1] != entry)
        fail_at_line(path, first_p_line + static_cast<int>(k - 1),
                     "the parameter record names directory entry " +
                         std::to_string(parameter_owner[k - 1]) + ", but it belongs to entry " +
                         std::to_string(entry) + " (a damaged file)");
    }
  }
}

}  // namespace

void write_step(const PatchSet& patch_set, const std::filesystem::path& path,
                const CadHeader& header) {
  const TopoDS_Shape shape = build_shape(patch_set);
  silence_messages();
  STEPControl_Controller::Init();
  set_static("write.step.schema", "AP214IS");
  set_static("write.step.unit", "MM");
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
    throw InputError("OpenCASCADE could not translate the result to STEP");
  // OpenCASCADE numbers the product name it is given ("name 1"); set it as given instead.
  const Handle(StepData_StepModel) model = writer.Model();
  for (int i = 1; i <= model->NbEntities(); ++i)
    if (const Handle(StepBasic_Product) product =
            Handle(StepBasic_Product)::DownCast(model->Value(i));
        !product.IsNull()) {
      product->SetId(ascii(header.product_name));
      product->SetName(ascii(header.product_name));
    }
  APIHeaderSection_MakeHeader make_header(model);
  make_header.SetName(ascii(path.filename().string()));
  make_header.SetTimeStamp(ascii(header_time("%Y-%m-%dT%H:%M:%S")));
  make_header.SetOriginatingSystem(ascii(kOriginatingSystem));
  make_header.SetDescriptionValue(1, ascii(description(patch_set, header)));
  make_header.Apply(model);
  const Handle(StepData_Protocol) protocol =
      Handle(StepData_Protocol)::DownCast(writer.WS()->Protocol());
  write_output_file(
      path,
      [&](std::ostream& out) {
        StepData_StepWriter step(model);
        set_round_trip_format(step.FloatWriter());
        step.SendModel(protocol);
        if (!step.Print(out))
          throw InputError("OpenCASCADE could not write '" + path.string() + "'");
      },
      false);
}

void write_iges(const PatchSet& patch_set, const std::filesystem::path& path,
                const CadHeader& header) {
  const TopoDS_Shape shape = build_shape(patch_set);
  silence_messages();
  IGESControl_Controller::Init();
  IGESControl_Writer writer("MM", 1);  // mode 1: faces as B-rep entities (types 186, 510, 514)
  if (!writer.AddShape(shape))
    throw InputError("OpenCASCADE could not translate the result to IGES");
  writer.ComputeModel();
  const Handle(IGESData_IGESModel) model = writer.Model();
  IGESData_GlobalSection global = model->GlobalSection();
  global.SetFileName(ascii(path.filename().string()));
  global.SetSendName(ascii(header.product_name));
  global.SetSystemId(ascii(kOriginatingSystem));
  global.SetAuthorName(ascii(""));  // OpenCASCADE's default is the login name: not reproducible
  global.SetIGESVersion(11);        // IGES 5.3
  global.SetDate(ascii(header_time("%Y%m%d.%H%M%S")));
  global.SetLastChangeDate(ascii(header_time("%Y%m%d.%H%M%S")));
  model->SetGlobalSection(global);
  Handle(TColStd_HSequenceOfHAsciiString) start = new TColStd_HSequenceOfHAsciiString;
  start->Append(ascii(description(patch_set, header)));
  model->SetStartSection(start);
  write_output_file(
      path,
      [&](std::ostream& out) {
        IGESData_IGESWriter iges(model);
        set_round_trip_format(iges.FloatWriter());
        iges.SendModel(IGESSelect_WorkLibrary::DefineProtocol());
        if (!iges.Print(out))
          throw InputError("OpenCASCADE could not write '" + path.string() + "'");
      },
      false);
}

// Throws InputError naming the first entity the reader could not load whole (a parameter of the
// wrong type, a reference to an entity of an unknown or misspelled type): OpenCASCADE transfers
// such an entity with a null part, and its translators dereference it.
void require_loaded_entities(XSControl_Reader& reader, const std::filesystem::path& path,
                             const char* format) {
  const Handle(Interface_InterfaceModel) model = reader.Model();
  const Interface_CheckIterator checks = reader.WS()->ModelCheckList(Standard_False);
  for (checks.Start(); checks.More(); checks.Next()) {
    const Handle(Interface_Check)& check = checks.Value();
    if (!check->HasFailed()) continue;
    std::string entity = "the file";
    if (checks.Number() > 0 && checks.Number() <= model->NbEntities())
      entity =
          "entity " + std::string(model->StringLabel(model->Value(checks.Number()))->ToCString());
    throw InputError(path.string() + ": cannot read " + format + ": " + entity + ": " +
                     check->CFail(1));
  }
}

PatchSet read_cad(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  const bool iges = extension == ".igs" || extension == ".iges";
  std::unique_ptr<XSControl_Reader> reader;
  if (extension == ".step" || extension == ".stp") {
    reader = std::make_unique<STEPControl_Reader>();
  } else if (iges) {
    IGESControl_Controller::Init();
    reader = std::make_unique<IGESControl_Reader>();
  } else {
    throw InputError("'" + path.string() + "' is not a STEP or IGES file");
  }
  if (!std::filesystem::is_regular_file(path))
    throw InputError("cannot open '" + path.string() + "' for reading");
  if (iges) check_iges_records(path);
  silence_messages();
  {
    const CollectedFailures failures;
    if (reader->ReadFile(path.string().c_str()) != IFSelect_RetDone)
      throw InputError(reader_failure(path, iges ? "IGES" : "STEP", failures.text()));
  }
  require_loaded_entities(*reader, path, iges ? "IGES" : "STEP");
  TopoDS_Shape shape;
  try {
    const OcctSignalGuard guard;
    OCC_CATCH_SIGNALS
    reader->TransferRoots();
    shape = reader->OneShape();
  } catch (const Standard_Failure& e) {
    throw InputError(path.string() + ": cannot read " + (iges ? "IGES" : "STEP") +
                     ": OpenCASCADE failed while transferring its shapes (" +
                     e.DynamicType()->Name() +
                     (*e.GetMessageString() ? std::string(": ") + e.GetMessageString() : "") + ")");
  }

  PatchSet set;
  set.method = "cad";
  int index = 0;
  for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next(), ++index) {
    const TopoDS_Face& face = TopoDS::Face(it.Current());
    const std::string where = path.string() + ": face " + std::to_string(index);
    Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
    Handle(Geom_BSplineSurface) bspline = Handle(Geom_BSplineSurface)::DownCast(surface);
    if (bspline.IsNull()) {
      try {
        double u0, u1, v0, v1;
        BRepTools::UVBounds(face, u0, u1, v0, v1);
        bspline = GeomConvert::SurfaceToBSplineSurface(
            new Geom_RectangularTrimmedSurface(surface, u0, u1, v0, v1));
      } catch (const Standard_Failure& e) {
        throw InputError(where +
                         ": cannot convert the surface to a B-spline: " + e.GetMessageString());
      }
    }
    Patch patch;
    patch.surface = from_occt(bspline, face.Orientation() == TopAbs_REVERSED, where);
    set.patches.push_back(std::move(patch));
  }
  if (set.patches.empty()) throw InputError("'" + path.string() + "' contains no faces");
  return set;
}

}  // namespace meshspline::io
