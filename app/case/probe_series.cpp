// CSV probe series: writer, recorder and reader.
#include "app/case/probe_series.hpp"

#include <filesystem>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace flumelab {

CsvProbeSink::CsvProbeSink(std::string directory, bool append) : directory_(std::move(directory)), append_(append) {
  std::filesystem::create_directories(directory_);
}

void CsvProbeSink::begin_table(const std::string& kind, const std::vector<ProbeColumn>& columns) {
  const std::string path = directory_ + "/" + kind + ".csv";
  auto file = std::make_unique<std::ofstream>(path, append_ ? std::ios::app : std::ios::trunc);
  if (!append_) {
    *file << "time_s";
    for (const auto& c : columns) *file << "," << c.name;
    *file << "\n";
  }
  *file << std::setprecision(9);
  if (!*file) throw std::runtime_error(path + ": cannot be written");
  files_.emplace_back(kind, std::move(file));
}

void CsvProbeSink::write_row(const std::string& kind, double time, const std::vector<double>& values) {
  for (auto& [name, file] : files_) {
    if (name != kind) continue;
    *file << time;
    for (double v : values) *file << "," << v;
    *file << "\n";
    file->flush();
    if (!*file) throw std::runtime_error(directory_ + "/" + name + ".csv: cannot be written (a full disk?)");
  }
}

ProbeRecorder::ProbeRecorder(const FlumeCase& flume, ProbeSeriesSink& sink) : sink_(sink) {
  for (ProbeTableKind kind : {ProbeTableKind::wave_gauges, ProbeTableKind::pressure, ProbeTableKind::velocity}) {
    ProbeTable table(kind, flume.config(), flume.layout());
    if (table.empty()) continue;
    sink_.begin_table(table.name(), table.columns());
    tables_.push_back(std::move(table));
  }
  paddle_ = flume.wavemaker();
  if (paddle_) sink_.begin_table("wavemaker", wavemaker_columns(flume.config()));
}

void ProbeRecorder::on_output(const Simulation& simulation, int) {
  for (const auto& table : tables_) sink_.write_row(table.name(), simulation.time(), table.sample(simulation));
  if (paddle_) sink_.write_row("wavemaker", simulation.time(), sample_wavemaker(paddle_, simulation.time()));
}

const std::vector<double>* ProbeSeries::column(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return &columns[k];
  return nullptr;
}

ProbeSeries read_probe_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the probe series");
  ProbeSeries series;
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw std::runtime_error(path + ":1: no header row (an empty or damaged file)");
  std::stringstream header(line);
  std::string cell;
  while (std::getline(header, cell, ',')) series.names.push_back(cell);
  series.columns.resize(series.names.size());
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::stringstream row(line);
    std::size_t k = 0;
    for (; k < series.names.size() && std::getline(row, cell, ','); ++k) {
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end == cell.c_str() || *end != '\0')
        throw std::runtime_error(path + ":" + std::to_string(number) + ": column '" + series.names[k] + "': '" + cell +
                                 "' is not a number");
      series.columns[k].push_back(value);
    }
    if (k != series.names.size() || std::getline(row, cell, ','))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": the row does not have the header's " +
                               std::to_string(series.names.size()) + " cells (a cut or damaged file?)");
  }
  return series;
}

}  // namespace flumelab
