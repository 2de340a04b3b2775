// Particle output for ParaView: vtkXMLUnstructuredGridWriter per step, a .pvd written as plain text.
#include "render/vtu_writer.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace flumelab {

namespace {

// Keeps the reader's first error message (and keeps VTK from printing it): a cut or damaged file is
// an error of the command, not a blank picture.
class ReaderErrors : public vtkCommand {
 public:
  static ReaderErrors* New() { return new ReaderErrors; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (message.empty() && data) message = static_cast<const char*>(data);
  }
  std::string message;
};

}  // namespace

namespace {

void add_field_value(vtkFieldData* field, const char* name, double value) {
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  field->AddArray(array);
}

double field_value(vtkFieldData* field, const char* name, double fallback) {
  vtkDataArray* array = field ? field->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : fallback;
}

// A point array that reads the caller's memory directly (VTK neither copies nor frees it).
template <class VtkArray, class Value>
vtkSmartPointer<VtkArray> wrap(const char* name, const Value* values, std::size_t count) {
  auto array = vtkSmartPointer<VtkArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(1);
  array->SetArray(const_cast<Value*>(values), static_cast<vtkIdType>(count), /*save=*/1);
  return array;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string xml_unescaped(std::string text) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [entity, character] : entities) {
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1)) {
      text.replace(at, std::strlen(entity), character);
    }
  }
  return text;
}

std::string dataset_line(const PvdEntry& entry) {
  char time[40];
  std::snprintf(time, sizeof time, "%.17g", entry.time);
  return std::string("    <DataSet timestep=\"") + time + "\" group=\"\" part=\"0\" file=\"" +
         xml_escaped(entry.file) + "\"/>\n";
}

constexpr const char* pvd_head = "<?xml version=\"1.0\"?>\n"
                       "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                       "  <Collection>\n";
constexpr const char* pvd_tail = "  </Collection>\n</VTKFile>\n";

}  // namespace

void write_vtu(const FieldView& view, const std::string& path) {
  view.check();
  if (!std::ofstream(path, std::ios::binary | std::ios::trunc)) {
    throw std::runtime_error("write_vtu: cannot write " + path);  // before VTK reports it on the console
  }
  const std::size_t n = view.count;
  vtkNew<vtkUnstructuredGrid> grid;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  double* xyz = static_cast<double*>(points->GetVoidPointer(0));
  for (std::size_t i = 0; i < n; ++i) {
    xyz[3 * i] = view.position[i].x();
    xyz[3 * i + 1] = view.position[i].y();
    xyz[3 * i + 2] = 0.0;
  }
  grid->SetPoints(points);

  // One vertex cell per particle, so that ParaView's surface views show the points.
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(n + 1));
  std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, vtkIdType(0));
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(n));
  std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkIdType(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_VERTEX, cells);

  vtkPointData* data = grid->GetPointData();
  if (view.pressure) data->AddArray(wrap<vtkDoubleArray>("pressure", view.pressure, n));
  if (view.velocity) {
    vtkNew<vtkDoubleArray> velocity;
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    velocity->SetNumberOfTuples(static_cast<vtkIdType>(n));
    vtkNew<vtkDoubleArray> speed;
    speed->SetName("speed");
    speed->SetNumberOfValues(static_cast<vtkIdType>(n));
    double* uvw = velocity->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i) {
      uvw[3 * i] = view.velocity[i].x();
      uvw[3 * i + 1] = view.velocity[i].y();
      uvw[3 * i + 2] = 0.0;
      speed->SetValue(static_cast<vtkIdType>(i), view.velocity[i].norm());
    }
    data->AddArray(velocity);
    data->SetActiveVectors("velocity");
    data->AddArray(speed);
  }
  if (view.density) data->AddArray(wrap<vtkDoubleArray>("density", view.density, n));
  if (view.kind) data->AddArray(wrap<vtkUnsignedCharArray>("kind", view.kind, n));
  if (view.pressure) data->SetActiveScalars("pressure");

  vtkFieldData* field = grid->GetFieldData();
  add_field_value(field, "TimeValue", view.time);
  add_field_value(field, "particle_spacing", view.particle_spacing);
  add_field_value(field, "smoothing_length", view.smoothing_length);
  add_field_value(field, "still_water_level", view.still_water_level);
  vtkNew<vtkStringArray> title;
  title->SetName("title");
  title->InsertNextValue(view.title);
  field->AddArray(title);

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);  // fastest zlib level: 46-48 instead of 76-80 ms per snapshot (README)
  writer->SetHeaderTypeToUInt64();
  vtkNew<ReaderErrors> errors;  // keeps VTK's own message off stderr
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    const unsigned long code = writer->GetErrorCode();
    const std::string why = code == vtkErrorCode::OutOfDiskSpaceError ? "No space left on device"
                            : code == vtkErrorCode::CannotOpenFileError ? "cannot open the file"
                                                                        : vtkErrorCode::GetStringFromErrorCode(code);
    throw std::runtime_error(path + ": cannot be written (" + why + ")");
  }
}


FieldSnapshot read_vtu(const std::string& path) {
  if (!std::ifstream(path).good()) throw std::runtime_error(path + ": cannot open the snapshot");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  vtkNew<ReaderErrors> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!errors->message.empty()) {
    std::string detail = errors->message;
    if (const std::size_t at = detail.find("): "); at != std::string::npos) detail = detail.substr(at + 3);
    while (!detail.empty() && (detail.back() == '\n' || detail.back() == ' ')) detail.pop_back();
    throw std::runtime_error(path + ": the snapshot is damaged or cut short (" + detail + ")");
  }
  if (!grid || reader->GetErrorCode() != 0) throw std::runtime_error(path + ": cannot be read as a VTU snapshot");
  FieldSnapshot snapshot;
  const vtkIdType n = grid->GetNumberOfPoints();
  snapshot.position.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i) {
    double xyz[3];
    grid->GetPoint(i, xyz);
    snapshot.position[i] = Eigen::Vector2d(xyz[0], xyz[1]);
  }
  vtkPointData* data = grid->GetPointData();
  if (vtkDataArray* velocity = data->GetArray("velocity")) {
    snapshot.velocity.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) {
      snapshot.velocity[i] = Eigen::Vector2d(velocity->GetComponent(i, 0), velocity->GetComponent(i, 1));
    }
  }
  auto read_scalars = [&](const char* name, auto& target) {
    vtkDataArray* array = data->GetArray(name);
    if (!array) return;
    target.resize(static_cast<std::size_t>(n));
    using Value = typename std::decay_t<decltype(target)>::value_type;
    for (vtkIdType i = 0; i < n; ++i) target[i] = static_cast<Value>(array->GetTuple1(i));
  };
  read_scalars("pressure", snapshot.pressure);
  read_scalars("density", snapshot.density);
  read_scalars("kind", snapshot.kind);
  vtkFieldData* field = grid->GetFieldData();
  snapshot.time = field_value(field, "TimeValue", 0.0);
  snapshot.particle_spacing = field_value(field, "particle_spacing", 0.0);
  snapshot.smoothing_length = field_value(field, "smoothing_length", 0.0);
  snapshot.still_water_level = field_value(field, "still_water_level", std::nan(""));
  if (auto* title = vtkStringArray::SafeDownCast(field ? field->GetAbstractArray("title") : nullptr)) {
    if (title->GetNumberOfValues() > 0) snapshot.title = title->GetValue(0);
  }
  return snapshot;
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("write_pvd: cannot write " + path);
  out << pvd_head;
  for (const PvdEntry& entry : entries) out << dataset_line(entry);
  out << pvd_tail;
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot be written (a full disk?)");
}

std::vector<PvdEntry> read_pvd(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("read_pvd: cannot open " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::regex dataset(R"re(<DataSet\b([^>]*)/?>)re");
  const std::regex timestep(R"re(\btimestep\s*=\s*"([^"]*)")re");
  const std::regex file(R"re(\bfile\s*=\s*"([^"]*)")re");
  std::vector<PvdEntry> entries;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it) {
    const std::string attributes = (*it)[1].str();
    std::smatch match;
    PvdEntry entry;
    if (std::regex_search(attributes, match, timestep)) entry.time = std::stod(match[1].str());
    if (std::regex_search(attributes, match, file)) entry.file = xml_unescaped(match[1].str());
    entries.push_back(entry);
  }
  return entries;
}

VtuSeriesWriter::VtuSeriesWriter(std::string directory, std::string base_name)
    : directory_(std::move(directory)), base_name_(std::move(base_name)), collection_(collection_path()) {
  std::filesystem::create_directories(directory_);
}

PvdAppender::PvdAppender(std::string path) : path_(std::move(path)) {}

void PvdAppender::append(const PvdEntry& entry) {
  if (closing_offset_ < 0) {  // an empty collection, whose closing tags the entries then replace
    write_pvd(path_, {});
    closing_offset_ = static_cast<long long>(std::filesystem::file_size(path_) - std::strlen(pvd_tail));
  }
  std::fstream out(path_, std::ios::binary | std::ios::in | std::ios::out);
  if (!out) throw std::runtime_error("PvdAppender: cannot update " + path_);
  out.seekp(closing_offset_);
  const std::string line = dataset_line(entry);
  out << line << pvd_tail;
  out.flush();
  if (!out) throw std::runtime_error(path_ + ": cannot be written (a full disk?)");
  closing_offset_ += static_cast<long long>(line.size());
}

void PvdAppender::reset(const std::vector<PvdEntry>& entries) {
  write_pvd(path_, entries);
  closing_offset_ = static_cast<long long>(std::filesystem::file_size(path_) - std::strlen(pvd_tail));
}

void VtuSeriesWriter::resume(const std::vector<PvdEntry>& entries) {
  entries_ = entries;
  collection_.reset(entries_);
}

std::string VtuSeriesWriter::collection_path() const {
  return (std::filesystem::path(directory_) / (base_name_ + ".pvd")).string();
}

std::string VtuSeriesWriter::write_step(const FieldView& view) {
  char name[64];
  std::snprintf(name, sizeof name, "_%06zu.vtu", entries_.size());
  const std::string file = base_name_ + name;
  const std::string path = (std::filesystem::path(directory_) / file).string();
  write_vtu(view, path);
  const PvdEntry entry{view.time, file};
  entries_.push_back(entry);

  collection_.append(entry);
  return path;
}

}  // namespace flumelab
