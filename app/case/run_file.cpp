// run.h5: meta, probe and energy tables, snapshots and the checkpoint link; its XDMF description.
#include "app/case/run_file.hpp"

#include "app/case/checkpoint_file.hpp"
#include "app/case/hdf5_file.hpp"
#include "app/case/parameters.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#ifndef FLUMELAB_VERSION
#define FLUMELAB_VERSION "unknown"
#endif
#ifndef FLUMELAB_GIT_REVISION
#define FLUMELAB_GIT_REVISION "unknown"
#endif

namespace flumelab {

namespace fs = std::filesystem;

std::string flumelab_version() { return FLUMELAB_VERSION; }
std::string flumelab_git_revision() { return FLUMELAB_GIT_REVISION; }

namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string snapshot_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%05d", index);
  return name;
}

// XDMF's name and precision of an element type.
std::pair<const char*, int> xdmf_number(Hdf5Element e) {
  switch (e) {
    case Hdf5Element::float64: return {"Float", 8};
    case Hdf5Element::float32: return {"Float", 4};
    case Hdf5Element::int16: return {"Int", 2};
    case Hdf5Element::int32: return {"Int", 4};
    case Hdf5Element::int64: return {"Int", 8};
    case Hdf5Element::uint8: return {"UChar", 1};
  }
  return {"Float", 8};
}

// The fields a snapshot keeps: every field of the name table that is not per-evaluation scratch.
template <class Visit>
void for_each_snapshot_field(const ParticleFields& fields, Visit&& visit) {
  fields.for_each_field([&](const FieldDescriptor& d, const auto& array) {
    if (d.role == FieldRole::scratch) return;
    using Value = typename std::decay_t<decltype(array)>::value_type;
    visit(d, hdf5_element(StateTraits<Value>::element), StateTraits<Value>::components,
          static_cast<const void*>(array.data()), array.size());
  });
}

std::string unit_of_column(const std::string& name) {
  // Energy columns carry their unit after the quantity: "kinetic_J_per_m", "water_area_m2".
  for (const char* unit : {"_J_per_m", "_m2", "_m_s", "_Pa", "_m", "_s"}) {
    const std::string u = unit;
    if (name.size() > u.size() && name.compare(name.size() - u.size(), u.size(), u) == 0) return u.substr(1);
  }
  return "";
}

}  // namespace

RunFileWriter::RunFileWriter(std::string run_directory, const FlumeCase& flume, std::string preset_text,
                             double flush_interval_seconds)
    : run_directory_(std::move(run_directory)),
      flume_(flume),
      preset_text_(std::move(preset_text)),
      flush_interval_(flush_interval_seconds) {
  std::error_code ignored;
  fs::create_directories(fs::path(run_directory_) / "snapshots", ignored);
}

void RunFileWriter::begin_table(const std::string& kind, const std::vector<ProbeColumn>& columns) {
  std::vector<std::string> names, units;
  for (const auto& c : columns) {
    names.push_back(c.name);
    units.push_back(c.unit);
  }
  begin_series("/probes/" + kind, names, units);
}

void RunFileWriter::write_row(const std::string& kind, double time, const std::vector<double>& values) {
  append("/probes/" + kind, time, values);
}

void RunFileWriter::begin_series(const std::string& path, const std::vector<std::string>& columns,
                                 const std::vector<std::string>& units) {
  RunTable& table = tables_[path];
  if (!table.columns.empty() && table.columns != columns)
    throw std::runtime_error(run_directory_ + "/run.h5: " + path + ": the resumed table has other columns");
  table.columns = columns;
  table.units = units;
  if (table.units.size() != columns.size()) {
    table.units.clear();
    for (const auto& c : columns) table.units.push_back(unit_of_column(c));
  }
  bool known = false;
  for (const auto& p : order_) known |= p == path;
  if (!known) order_.push_back(path);
}

void RunFileWriter::append(const std::string& path, double time, const std::vector<double>& values) {
  auto found = tables_.find(path);
  if (found == tables_.end()) throw std::logic_error("RunFileWriter: no table " + path);
  found->second.time.push_back(time);
  found->second.rows.push_back(values);
}

void RunFileWriter::write_snapshot(const Simulation& simulation, int index) {
  const auto start = Clock::now();
  const std::string name = snapshot_name(index);
  const std::string path = (fs::path(run_directory_) / "snapshots" / (name + ".h5")).string();
  const std::string temporary = path + ".tmp";
  {
    Hdf5File file = Hdf5File::create(temporary);
    for_each_snapshot_field(simulation.particles(), [&](const FieldDescriptor& d, Hdf5Element element,
                                                        std::size_t components, const void* data, std::size_t count) {
      std::vector<std::uint64_t> dims{count};
      if (components > 1) dims.push_back(components);
      const std::string dataset = "/" + d.name;
      file.write(dataset, element, dims, data, true);
      file.set_attribute(dataset, "unit", d.unit);
      file.set_attribute(dataset, "description", d.description);
    });
    file.set_attribute("/", "time_s", simulation.time());
    file.set_attribute("/", "index", static_cast<double>(index));
    file.set_attribute("/", "particle_spacing_m", simulation.particle_spacing());
    file.set_attribute("/", "smoothing_length_m", simulation.smoothing_length());
    file.close();
  }
  commit_file(temporary, path);
  snapshot_bytes_ += fs::file_size(path);
  while (!snapshots_.empty() && snapshots_.back().index >= index) snapshots_.pop_back();
  snapshots_.push_back({index, simulation.time(), simulation.particles().size()});
  snapshot_ms_ += elapsed_ms(start);
}

void RunFileWriter::write_file(const std::string& path) const {
  const CaseConfig& config = flume_.config();
  Hdf5File file = Hdf5File::create(path);
  file.make_group("/meta");
  file.set_attribute("/", "flumelab_version", flumelab_version());
  file.set_attribute("/", "git_revision", flumelab_git_revision());
  file.set_attribute("/", "case", config.case_info.name);
  file.set_attribute("/", "layout",
                     "see the README: /meta, /probes/<kind>, /energy, /snapshots/<index>, /analysis, /checkpoint");
  file.write_string("/meta/preset_toml", preset_text_);
  file.set_attribute("/meta", "flumelab_version", flumelab_version());
  file.set_attribute("/meta", "git_revision", flumelab_git_revision());
  file.set_attribute("/meta", "length_unit", "m");
  file.set_attribute("/meta", "time_unit", "s");
  file.set_attribute("/meta", "pressure_unit", "Pa");
  file.set_attribute("/meta", "mass_unit", "kg per metre of flume width (2D)");
  file.set_attribute("/meta", "particle_spacing_m", flume_.simulation().particle_spacing());
  file.set_attribute("/meta", "smoothing_length_m", flume_.simulation().smoothing_length());
  file.set_attribute("/meta", "sound_speed_m_s", flume_.simulation().sound_speed());
  file.set_attribute("/meta", "particles", static_cast<double>(flume_.simulation().particles().size()));
  file.set_attribute("/meta", "fluid_particles", static_cast<double>(flume_.simulation().fluid_count()));
  if (flume_.wavemaker()) {
    const LinearWave wave = piston_settings(config).wave;
    file.make_group("/meta/linear_theory");
    const std::string g = "/meta/linear_theory";
    file.set_attribute(g, "period_s", wave.period);
    file.set_attribute(g, "height_m", wave.height);
    file.set_attribute(g, "depth_m", wave.depth);
    file.set_attribute(g, "wavelength_m", wave.length);
    file.set_attribute(g, "wavenumber_rad_per_m", wave.wavenumber);
    file.set_attribute(g, "kd", wave.kd());
    file.set_attribute(g, "phase_speed_m_s", wave.phase_speed);
    file.set_attribute(g, "group_speed_m_s", wave.group_speed);
    file.set_attribute(g, "H_over_L", wave.length > 0.0 ? wave.height / wave.length : 0.0);
    file.set_attribute(g, "d_over_L", wave.length > 0.0 ? wave.depth / wave.length : 0.0);
  }
  const FlumeLayout& layout = flume_.layout();
  file.make_group("/meta/structure");
  file.set_attribute("/meta/structure", "type", choice_name("structure.type", config));
  for (const WallLayout& w : layout.walls) {
    const std::string g = "/meta/structure/" + w.name;
    file.make_group(g);
    file.set_attribute(g, "x_m", w.x_seaward);
    file.set_attribute(g, "thickness_m", w.thickness);
    file.set_attribute(g, "height_m", w.height);
    file.set_attribute(g, "porosity_requested", w.slots.porosity_requested);
    file.set_attribute(g, "porosity_realised", w.slots.porosity_realised);
    file.set_attribute(g, "slots", static_cast<double>(w.slots.slots.size()));
    file.set_attribute(g, "slot_height_m", w.slot_height);
  }
  for (const std::string& name : order_) {
    const RunTable& table = tables_.at(name);
    const std::size_t rows = table.time.size(), columns = table.columns.size();
    file.write_doubles(name + "/time", table.time, {rows}, true);
    file.set_attribute(name + "/time", "unit", "s");
    std::vector<double> values;
    values.reserve(rows * columns);
    for (const auto& row : table.rows) values.insert(values.end(), row.begin(), row.end());
    file.write_doubles(name + "/values", values, {rows, columns}, true);
    file.set_attribute(name + "/values", "columns", table.columns);
    file.set_attribute(name + "/values", "units", table.units);
    file.set_attribute(name, "columns", table.columns);
  }
  file.make_group("/snapshots");
  std::vector<double> times;
  for (const RunSnapshotEntry& s : snapshots_) {
    file.external_link("/snapshots/" + snapshot_name(s.index), "snapshots/" + snapshot_name(s.index) + ".h5", "/");
    times.push_back(s.time);
  }
  file.write_doubles("/snapshot_times", times);
  file.set_attribute("/snapshot_times", "unit", "s");
  if (checkpoint_linked_) file.external_link("/checkpoint", "checkpoint.h5", "/checkpoint");
  // /analysis is added by `flumelab analyze` once the run is finished.
  file.close();
}

void RunFileWriter::write_xdmf(const std::string& path) const {
  std::ofstream out(path);
  out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  out << std::setprecision(12);
  for (const RunSnapshotEntry& s : snapshots_) {
    const std::string file = "snapshots/" + snapshot_name(s.index) + ".h5";
    const std::size_t n = s.particles;
    out << "   <Grid Name=\"snapshot_" << snapshot_name(s.index) << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << s.time << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
        << "    <Geometry GeometryType=\"XY\">\n     <DataItem Dimensions=\"" << n
        << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << file << ":/position</DataItem>\n"
        << "    </Geometry>\n";
    for_each_snapshot_field(flume_.simulation().particles(), [&](const FieldDescriptor& d, Hdf5Element element,
                                                                 std::size_t components, const void*, std::size_t) {
      if (d.name == "position") return;
      const auto [type, precision] = xdmf_number(element);
      out << "    <Attribute Name=\"" << d.name << "\" AttributeType=\"" << (components == 1 ? "Scalar" : "Vector")
          << "\" Center=\"Node\">\n     <DataItem Dimensions=\"" << n;
      if (components > 1) out << " " << components;
      out << "\" NumberType=\"" << type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file << ":/"
          << d.name << "</DataItem>\n    </Attribute>\n";
    });
    out << "   </Grid>\n";
  }
  out << "  </Grid>\n </Domain>\n</Xdmf>\n";
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot be written (a full disk?)");
}

bool RunFileWriter::flush(bool force) {
  const auto now = Clock::now();
  if (!force && flushed_once_ && std::chrono::duration<double>(now - last_flush_).count() < flush_interval_)
    return false;
  const auto start = Clock::now();
  const fs::path run(run_directory_);
  // /analysis of an earlier `analyze` survives a rewrite only when the run is resumed: a new run has none.
  const std::string path = (run / "run.h5").string(), temporary = path + ".tmp";
  write_file(temporary);
  commit_file(temporary, path);
  const std::string xdmf = (run / "run.xdmf").string();
  write_xdmf(xdmf + ".tmp");
  commit_file(xdmf + ".tmp", xdmf);
  last_flush_ = now;
  flushed_once_ = true;
  flush_ms_ += elapsed_ms(start);
  return true;
}

void RunFileWriter::resume(std::size_t rows, int last_snapshot) {
  const std::string path = (fs::path(run_directory_) / "run.h5").string();
  if (!fs::exists(path)) return;
  const Hdf5File file = Hdf5File::open(path);
  auto keep = [&](const std::string& name) {
    if (!file.exists(name + "/values")) return;
    RunTable table;
    table.columns = file.string_list_attribute(name + "/values", "columns");
    table.units = file.string_list_attribute(name + "/values", "units");
    const std::vector<double> time = file.read_doubles(name + "/time");
    const std::vector<double> values = file.read_doubles(name + "/values");
    const std::size_t columns = table.columns.size(), kept = std::min(rows, time.size());
    for (std::size_t r = 0; r < kept; ++r) {
      table.time.push_back(time[r]);
      table.rows.emplace_back(values.begin() + r * columns, values.begin() + (r + 1) * columns);
    }
    tables_[name] = std::move(table);
    bool known = false;
    for (const auto& p : order_) known |= p == name;
    if (!known) order_.push_back(name);
  };
  if (file.exists("/probes"))
    for (const std::string& kind : file.members("/probes")) keep("/probes/" + kind);
  keep("/energy");
  for (RunSnapshotEntry entry : RunReader(run_directory_).snapshots())
    if (entry.index <= last_snapshot) {
      entry.particles = flume_.simulation().particles().size();
      snapshots_.push_back(entry);
    }
  checkpoint_linked_ = fs::exists(fs::path(run_directory_) / "checkpoint.h5");
}

void RunFileOutput::on_output(const Simulation& simulation, int output_index) {
  if (output_index % stride_ == 0) file_.write_snapshot(simulation, output_index / stride_);
  file_.flush(false);
}

void RunFileOutput::on_finish(const Simulation&) { file_.flush(true); }

// ---- reading ----------------------------------------------------------------------------------

RunReader::RunReader(std::string run_directory) : run_directory_(std::move(run_directory)) {
  has_h5_ = fs::is_regular_file(fs::path(run_directory_) / "run.h5");
}

std::string RunReader::path() const { return (fs::path(run_directory_) / "run.h5").string(); }

namespace {

std::string table_path(const std::string& kind) { return kind == "energy" ? "/energy" : "/probes/" + kind; }
fs::path csv_path(const std::string& run_directory, const std::string& kind) {
  return kind == "energy" ? fs::path(run_directory) / "energy.csv" : fs::path(run_directory) / "probes" / (kind + ".csv");
}

}  // namespace

bool RunReader::has_probe_table(const std::string& kind) const {
  if (has_h5_) return Hdf5File::open(path()).exists(table_path(kind) + "/values");
  return fs::is_regular_file(csv_path(run_directory_, kind));
}

ProbeSeries read_run_probes(const std::string& run_directory, const std::string& kind) {
  return RunReader(run_directory).probe_series(kind);
}

bool has_run_probes(const std::string& run_directory, const std::string& kind) {
  return RunReader(run_directory).has_probe_table(kind);
}

ProbeSeries RunReader::probe_series(const std::string& kind) const {
  if (!has_h5_) return read_probe_csv(csv_path(run_directory_, kind).string());
  const Hdf5File file = Hdf5File::open(path());
  const std::string table = table_path(kind);
  if (!file.exists(table + "/values"))
    throw std::runtime_error(path() + ": " + table + ": no such probe table in this run");
  ProbeSeries series;
  series.names.push_back("time_s");
  for (const auto& c : file.string_list_attribute(table + "/values", "columns")) series.names.push_back(c);
  series.columns.resize(series.names.size());
  series.columns[0] = file.read_doubles(table + "/time");
  const std::vector<double> values = file.read_doubles(table + "/values");
  const std::size_t columns = series.names.size() - 1, rows = series.columns[0].size();
  if (values.size() != rows * columns)
    throw std::runtime_error(path() + ": " + table + "/values: " + std::to_string(values.size()) + " values for " +
                             std::to_string(rows) + " rows of " + std::to_string(columns) + " columns");
  for (std::size_t c = 0; c < columns; ++c) {
    series.columns[c + 1].resize(rows);
    for (std::size_t r = 0; r < rows; ++r) series.columns[c + 1][r] = values[r * columns + c];
  }
  return series;
}

std::string RunReader::preset_text() const {
  if (has_h5_) return Hdf5File::open(path()).read_string("/meta/preset_toml");
  std::ifstream in(fs::path(run_directory_) / "preset.toml");
  if (!in) throw std::runtime_error(run_directory_ + "/preset.toml: cannot be read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<RunSnapshotEntry> RunReader::snapshots() const {
  std::vector<RunSnapshotEntry> entries;
  if (!has_h5_) return entries;
  const Hdf5File file = Hdf5File::open(path());
  if (!file.exists("/snapshot_times")) return entries;
  const std::vector<double> times = file.read_doubles("/snapshot_times");
  const std::vector<std::string> links = file.members("/snapshots");
  for (std::size_t k = 0; k < links.size() && k < times.size(); ++k) entries.push_back({std::stoi(links[k]), times[k], 0});
  return entries;
}

std::uintmax_t export_packed_h5(const std::string& run_directory, const std::string& path) {
  const RunReader reader(run_directory);
  if (!reader.has_run_file()) throw std::runtime_error(run_directory + "/run.h5: no run file to export from");
  const Hdf5File source = Hdf5File::open(reader.path());
  const std::string temporary = path + ".tmp";
  {
    Hdf5File target = Hdf5File::create(temporary);
    Hdf5Handle copy(H5Pcreate(H5P_OBJECT_COPY));
    H5Pset_copy_object(copy.id(), H5O_COPY_EXPAND_EXT_LINK_FLAG);
    for (const std::string& name : source.members("/")) {
      if (!source.exists("/" + name)) continue;  // a dangling link (a checkpoint not written yet)
      if (H5Ocopy(source.id(), name.c_str(), target.id(), name.c_str(), copy.id(), H5P_DEFAULT) < 0)
        throw_hdf5_error(reader.path(), "/" + name, "cannot copy into " + temporary);
    }
    // The root's attributes (version, revision, case) go with it.
    for (const char* attribute : {"flumelab_version", "git_revision", "case", "layout"})
      if (source.has_attribute("/", attribute))
        target.set_attribute("/", attribute, source.string_attribute("/", attribute));
    target.set_attribute("/", "packed_from", fs::absolute(run_directory).string());
    target.close();
  }
  commit_file(temporary, path);
  return fs::file_size(path);
}

std::vector<std::string> export_probe_csv(const std::string& run_directory) {
  const RunReader reader(run_directory);
  if (!reader.has_run_file()) throw std::runtime_error(run_directory + "/run.h5: no run file to export from");
  const Hdf5File file = Hdf5File::open(reader.path());
  std::vector<std::string> written;
  auto write_table = [&](const std::string& kind, const std::string& path, int precision) {
    const ProbeSeries series = reader.probe_series(kind);
    std::ofstream out(path);
    for (std::size_t c = 0; c < series.names.size(); ++c) out << (c ? "," : "") << series.names[c];
    out << "\n" << std::setprecision(precision);
    for (std::size_t r = 0; r < series.columns[0].size(); ++r) {
      for (std::size_t c = 0; c < series.names.size(); ++c) out << (c ? "," : "") << series.columns[c][r];
      out << "\n";
    }
    out.flush();
    if (!out) throw std::runtime_error(path + ": cannot be written (a full disk?)");
    written.push_back(path);
  };
  fs::create_directories(fs::path(run_directory) / "probes");
  if (file.exists("/probes"))
    for (const std::string& kind : file.members("/probes"))
      write_table(kind, (fs::path(run_directory) / "probes" / (kind + ".csv")).string(), 9);
  if (file.exists("/energy/values")) write_table("energy", (fs::path(run_directory) / "energy.csv").string(), 12);
  return written;
}

}  // namespace flumelab
