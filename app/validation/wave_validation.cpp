// Wave validation cases of the paper (sections 2.2, 2.3) measured from probe series only.
#include "app/validation/wave_validation.hpp"

#include "app/case/run_file.hpp"
#include "app/case/case_runner.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/probe_series.hpp"
#include "app/case/reflection_report.hpp"
#include "app/case/run_directory.hpp"

#include "app/case/flume_case.hpp"
#include "app/case/probe_tables.hpp"
#include "app/validation/validation_rows.hpp"
#include "engine/analysis/wave_train_windows.hpp"
#include "engine/waves/goda_wave_pressure.hpp"
#include "engine/waves/linear_wave_theory.hpp"
#include "engine/waves/nonlinear_standing_wave.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>

namespace flumelab {

namespace {

// Whether a run's preset text simulates exactly what `config` does: equal presets once the run's
// [analysis] section (what is measured, not what is simulated) is replaced by config's.
bool same_simulation(const std::string& run_preset, const CaseConfig& config) {
  if (run_preset.empty()) return false;
  try {
    CaseConfig run = parse_preset(run_preset, "preset.toml");
    run.analysis = config.analysis;
    return write_preset(run) == write_preset(config);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

void run_or_reuse(const CaseConfig& config, const std::string& run_directory, bool quiet, bool reuse) {
  if (reuse && run_finished(run_directory) && same_simulation(read_run_file(run_directory, "preset.toml"), config)) {
    if (!quiet) std::fprintf(stderr, "flumelab validate: analysing the finished run in %s\n", run_directory.c_str());
    return;
  }
  run_case(config, run_directory, quiet, true, apply_thread_count(0));  // the threads validate runs on
}

namespace validation_rows {

ValidationRow row(const std::string& case_name, const std::string& quantity, double theory, double paper, double ours,
                  double tolerance) {
  ValidationRow r;
  r.case_name = case_name;
  r.quantity = quantity;
  r.reference = "linear theory";
  r.theory = theory;
  r.paper = paper;
  r.ours = ours;
  r.error = std::abs(ours - theory) / std::abs(theory);
  r.tolerance = tolerance;
  r.pass = std::isfinite(ours) && r.error <= tolerance;
  return r;
}

// A quantity whose theory value is 0 (a loss per metre): the error is |ours| itself.
ValidationRow zero_row(const std::string& case_name, const std::string& quantity, double ours, double tolerance) {
  ValidationRow r;
  r.case_name = case_name;
  r.quantity = quantity;
  r.reference = "theory 0";
  r.theory = 0.0;
  r.paper = std::nan("");
  r.ours = ours;
  r.error = std::abs(ours);
  r.tolerance = tolerance;
  r.pass = std::isfinite(ours) && r.error <= tolerance;
  return r;
}

const std::vector<double>& column(const ProbeSeries& series, const std::string& name) {
  const auto* c = series.column(name);
  if (!c) throw std::runtime_error("probe column '" + name + "' missing");
  return *c;
}

// The case's wave train: started by the paddle at x = 0 with the preset's ramp, reflected by the end
// of the open flume, travelling at linear theory's group speed.
WaveTrainTravel wave_train_travel(const CaseConfig& config, const FlumeLayout& layout, const LinearWave& wave) {
  WaveTrainTravel travel;
  travel.paddle_x = 0.0;
  travel.face_x = layout.open_water_end_x;
  travel.group_speed = wave.group_speed;
  travel.ramp_s = config.wavemaker.ramp_periods * wave.period;
  travel.period = wave.period;
  return travel;
}

// A quarter period off each end of a window between two arrivals: the fronts are not sharp.
double front_margin(const LinearWave& wave) { return 0.25 * wave.period; }

// The water's area under its free surface (energy.csv) over [start, end] against the run's start,
// judged, and the particles' volume sum m/rho beside it, reported.
void add_conservation_rows(std::vector<ValidationRow>& rows, const std::string& name, const std::string& run_directory,
                           double start, double end, const WaveValidationTolerances& tol) {
  const ProbeSeries energy = read_run_probes(run_directory, "energy");
  const std::vector<double>& time = energy.columns.at(0);
  auto mean_over = [&](const std::vector<double>& values) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < time.size(); ++k)
      if (time[k] >= start - 1e-9 && time[k] <= end + 1e-9 && std::isfinite(values[k])) sum += values[k], ++count;
    return count ? sum / count : std::nan("");
  };
  const std::vector<double>& area = column(energy, "water_area_m2");
  ValidationRow a =
      row(name, "water area, last period / start", 1.0, std::nan(""), mean_over(area) / area.front(), tol.long_run_area);
  a.reference = "the start (conserved)";
  rows.push_back(a);
  const std::vector<double>& volume = column(energy, "fluid_volume_m2");
  ValidationRow v = row(name, "particle volume sum m/rho, last period / start", 1.0, std::nan(""),
                        mean_over(volume) / volume.front(), tol.long_run_area);
  v.reference = "the start (conserved)";
  rows.push_back(report_only(v));
}

double gauge_x(const CaseConfig& config, const FlumeLayout& layout, const std::string& name) {
  for (const auto& probe : config.probes)
    if (probe.name == name) {
      std::string problem;
      const double x = probe_x(probe, layout, &problem);
      if (!problem.empty()) throw std::runtime_error("probe '" + name + "': " + problem);
      return x;
    }
  throw std::runtime_error(config.case_info.name + ": the preset declares no gauge '" + name + "'");
}

}  // namespace validation_rows

using namespace validation_rows;

namespace {

std::string window_text(const TimeWindow& w) {
  char text[48];
  std::snprintf(text, sizeof text, "%.2f-%.2f s", w.start, w.end);
  return text;
}

// A judged row: the preset's analysis window lies inside the interval where the wave field is
// stationary (its seconds outside it, 0 to pass).
ValidationRow window_row(const std::string& case_name, const CaseConfig& config, const TimeWindow& clean) {
  const TimeWindow used{config.analysis.window_start_s, config.analysis.window_end_s};
  const double outside = std::max(0.0, clean.start - used.start) + std::max(0.0, used.end - clean.end);
  ValidationRow r = zero_row(case_name,
                             "analysis window " + window_text(used) + ": seconds outside the transient-free " +
                                 window_text(clean),
                             outside, 0.0);
  r.reference = "travel times (group speed)";
  return r;
}

// The incident wave as a laboratory measures it: at A1-A2 while only the incident wave passes them
// (after its full height arrived, before the face's reflection), its height the crest-to-trough range
// of the phase-averaged record, averaged over the pair (L/4 apart, which cancels a small reflected
// part). A Goda-Suzuki first harmonic of a steep wave lies below its height (third-order Stokes: by
// 3/8 (k a)^2, 2.4 % for the 2.2 wave) and is reported beside it. Measured in a window across the
// paddle's answer to the reflection, as it was before, these rows read the absorber's start-up.
// Returns that first harmonic's height 2 a_I (m; NaN where A1-A2 have no two whole periods of the
// incident wave alone).
double add_incident_rows(std::vector<ValidationRow>& rows, const std::string& name, const CaseConfig& config,
                         const std::string& run_directory, const WaveValidationTolerances& tol) {
  const FlumeLayout layout = flume_layout(config);
  const LinearWave wave = make_linear_wave(config.wavemaker.period_s, config.wavemaker.height_m, config.water.depth_m,
                                           config.physics.gravity_m_s2);
  const WaveTrainTravel travel = wave_train_travel(config, layout, wave);
  const ProbeSeries gauges = read_run_probes(run_directory, "wave_gauges");
  const auto& time = gauges.columns.at(0);
  const double target = config.wavemaker.height_m, margin = front_margin(wave);
  struct PairHeight {
    TimeWindow window;
    double height = std::nan("");
    double x = 0.0;
  };
  auto pair_height = [&](const std::string& first, const std::string& second) {
    PairHeight p;
    const double x1 = gauge_x(config, layout, first), x2 = gauge_x(config, layout, second);
    p.x = x1;
    p.window = whole_periods(incident_only_window(travel, x1, x2), wave.period, margin, config.time.output_interval_s);
    if (p.window.length() < 2.0 * wave.period - 1e-9) return p;  // no two whole periods of incident wave alone
    p.height = 0.5 * (phase_averaged_range(time, column(gauges, first + "_eta_m"), wave.period, p.window.start,
                                           p.window.end) +
                      phase_averaged_range(time, column(gauges, second + "_eta_m"), wave.period, p.window.start,
                                           p.window.end));
    return p;
  };
  const PairHeight a = pair_height("A1", "A2");
  rows.push_back(row(name, "incident H before the reflection (A1-A2, " + window_text(a.window) + ") / H", 1.0,
                     std::nan(""), a.height / target, tol.incident_height));
  double first_harmonic_height = std::nan("");
  if (std::isfinite(a.height)) {
    const ReflectionReport goda = analyze_reflection(run_directory, config, {"A1", "A2"}, a.window.start, a.window.end);
    first_harmonic_height = goda.two_gauge.incident_height;
    rows.push_back(report_only(row(name, "incident first harmonic 2 a_I (Goda-Suzuki, same window) / H", 1.0,
                                   std::nan(""), goda.two_gauge.incident_height / target, 1.0)));
    ValidationRow clean = zero_row(name, "reflected part in that window (Goda-Suzuki K_r, A1-A2)",
                                   goda.two_gauge.reflection_coefficient, 1.0);
    clean.reference = "0: incident only";
    rows.push_back(report_only(clean));
  }
  // The loss from A to B, each pair in its own incident-only window (where B has two whole periods
  // of it; in the 2.3 flume it has not, and the progressive-wave case judges the loss).
  const PairHeight b = pair_height("B1", "B2");
  if (std::isfinite(a.height) && std::isfinite(b.height)) {
    const double decay = (a.height - b.height) / a.height / (b.x - a.x);
    rows.push_back(zero_row(name, "incident-height decay per metre (A -> B, before the reflection)", decay,
                            tol.decay_per_metre));
  }
  // The face's reflection where B1-B2 stand in the formed standing wave before the paddle answers.
  // Reported, not judged: the solid caisson reflects fully in theory.
  const double face = layout.open_water_end_x;
  const double b1 = gauge_x(config, layout, "B1"), b2 = gauge_x(config, layout, "B2");
  const TimeWindow standing =
      whole_periods(standing_wave_window(travel, face - std::max(b1, b2), face - std::min(b1, b2)), wave.period, margin, config.time.output_interval_s);
  if (standing.length() >= 2.0 * wave.period - 1e-9) {
    const ReflectionReport r = analyze_reflection(run_directory, config, {"B1", "B2"}, standing.start, standing.end);
    rows.push_back(report_only(row(name, "reflection coefficient K_r (B1-B2, " + window_text(standing) + ")", 1.0,
                                   std::nan(""), r.two_gauge.reflection_coefficient, 1.0)));
  }
  return first_harmonic_height;
}

}  // namespace

namespace {

// The standing wave's envelope along a wave-gauge line: the range of the phase-averaged record at
// each gauge (the noise that is not locked to the period averages out), by distance from the face.
struct Envelope {
  std::vector<double> distance, range;
};

// `per_period`: the mean of each period's own range instead, which a slow drift of the phase over a
// long window does not lower (the 40-period case averages ten periods of a standing wave whose
// phase wanders as the paddle and the face trade reflections; phase averaging read its periods
// 10-20 at 0.91 of 2H where each period's range is 1.0-1.1).
Envelope gauge_line_envelope(const CaseConfig& config, const ProbeSeries& gauges, double face, double start, double end,
                             bool per_period = false) {
  Envelope e;
  for (const ProbeSpec& probe : config.probes) {
    if (probe.kind != ProbeKind::wave_gauge_line) continue;
    for (const double x : wave_gauge_line_positions(probe)) {
      const std::vector<double>* eta = gauges.column(wave_gauge_line_column(probe, x));
      if (!eta) continue;
      e.distance.push_back(face - x);
      e.range.push_back(per_period ? mean_period_range(gauges.columns.at(0), *eta, config.wavemaker.period_s, start, end)
                                   : phase_averaged_range(gauges.columns.at(0), *eta, config.wavemaker.period_s, start, end));
    }
  }
  return e;
}

// The envelope's largest (or smallest) range within `half_width` of `distance`, and where it lies: a
// parabola through the extreme gauge and its neighbours, of the range at an antinode (cos-like) and
// of its square at a node, where the range is a hyperbola, sqrt(r0^2 + (2 H k (x - x0))^2), sharper
// than the gauges' spacing resolves (L/40 apart, a parabola of the range itself read the nodes 0.01
// of 2H high).
std::pair<double, double> envelope_extreme(const Envelope& e, double distance, double half_width, bool largest) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(e.distance.size()); ++k) {
    if (std::abs(e.distance[k] - distance) > half_width || !std::isfinite(e.range[k])) continue;
    if (best < 0 || (largest ? e.range[k] > e.range[best] : e.range[k] < e.range[best])) best = k;
  }
  if (best < 0) return {std::nan(""), std::nan("")};
  if (best == 0 || best + 1 == static_cast<int>(e.distance.size())) return {e.range[best], e.distance[best]};
  auto value = [&](int k) { return largest ? e.range[k] : e.range[k] * e.range[k]; };
  const double y0 = value(best - 1), y1 = value(best), y2 = value(best + 1);
  const double curvature = y0 - 2.0 * y1 + y2, step = 0.5 * (e.distance[best + 1] - e.distance[best - 1]);
  const double offset = std::abs(curvature) > 1e-15 ? std::clamp(0.5 * (y0 - y2) / curvature, -1.0, 1.0) : 0.0;
  const double extreme = y1 - 0.25 * (y0 - y2) * offset;
  return {largest ? extreme : std::sqrt(std::max(0.0, extreme)), e.distance[best] + offset * step};
}

}  // namespace

std::vector<ValidationRow> validate_standing_wave(const CaseConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tol, bool quiet, bool reuse) {
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries gauges = read_run_probes(run_directory, "wave_gauges");
  const auto& time = gauges.columns.at(0);
  const double period = config.wavemaker.period_s, two_h = 2.0 * config.wavemaker.height_m;
  const double start = config.analysis.window_start_s, end = config.analysis.window_end_s;
  const std::string name = "standing wave (paper 2.2)";
  const FlumeLayout layout = flume_layout(config);
  const LinearWave wave = make_linear_wave(period, config.wavemaker.height_m, config.water.depth_m,
                                           config.physics.gravity_m_s2);
  const Envelope envelope = gauge_line_envelope(config, gauges, layout.open_water_end_x, start, end);
  // Where the envelope is measured, the gauges at linear theory's nodes and antinodes are reported
  // and the envelope's own extremes judged: the steep wave's nodes and antinodes are not quite
  // where linear theory puts them (its wavelength is shorter), and finer resolution makes more of
  // that wave.
  const bool judge_envelope = !envelope.distance.empty();
  std::vector<ValidationRow> rows;
  // Everything measured here lies within `farthest` of the face: the window must fall after the
  // standing wave formed there and before the paddle's answer to the reflection comes back.
  double farthest = envelope.distance.empty() ? 0.0 : *std::max_element(envelope.distance.begin(), envelope.distance.end());
  for (const char* g : {"G1", "G2", "G3", "G4", "G5", "G6"})
    farthest = std::max(farthest, layout.open_water_end_x - gauge_x(config, layout, g));
  const TimeWindow formed = standing_wave_window(wave_train_travel(config, layout, wave), 0.0, farthest);
  const double margin = front_margin(wave);
  rows.push_back(window_row(name, config, {formed.start + margin, formed.end - margin}));
  // The incident wave first: the antinodes are judged against what a full reflection makes of it.
  std::vector<ValidationRow> incident;
  const double incident_first_harmonic = add_incident_rows(incident, name, config, run_directory, tol);
  // Linear theory's antinode range is 2H. The 2.2 wave is too steep for it: a full reflection keeps
  // the free first harmonic a_I of the incident wave, and the fully nonlinear standing wave whose
  // fundamental is 2 a_I has a wall range 8.5 % above 4 a_I (its first harmonic's bound cos 3kx
  // part adds at the wall). So the antinodes are judged against that standing wave, of the incident
  // first harmonic measured at A1-A2 before the reflection, and reported against 2H.
  double antinode_target = two_h;
  std::string antinode_reference = "linear theory";
  if (std::isfinite(incident_first_harmonic) && incident_first_harmonic > 0.0) {
    const NonlinearFullReflection exact = nonlinear_full_reflection(wave, 0.5 * incident_first_harmonic);
    antinode_target = exact.surface_range;
    antinode_reference = "fully nonlinear full reflection of the measured 2 a_I";
    ValidationRow r = row(name, "fully nonlinear antinode range of the measured 2 a_I (m)", two_h, std::nan(""),
                          exact.surface_range, 1.0);
    rows.push_back(report_only(r));
  }
  auto antinode_row = [&](const std::string& quantity, double paper, double range) {
    ValidationRow r = row(name, quantity, antinode_target, paper, range, tol.antinode_range);
    r.reference = antinode_reference;
    return r;
  };
  int n = 1;
  for (const char* g : {"G2", "G4", "G6"}) {
    const double range = phase_averaged_range(time, column(gauges, std::string(g) + "_eta_m"), period, start, end);
    ValidationRow r = antinode_row(std::string("antinode ") + g + " surface range (m)",
                                   std::string(g) == "G2" ? 0.158 : std::nan(""), range);
    rows.push_back(judge_envelope ? report_only(r) : r);
    if (judge_envelope) {
      const auto [largest, at] = envelope_extreme(envelope, n * 0.5 * wave.length, 0.25 * wave.length, true);
      char quantity[96];
      std::snprintf(quantity, sizeof quantity, "antinode %d envelope maximum range (m)", n);
      rows.push_back(antinode_row(quantity, n == 1 ? 0.158 : std::nan(""), largest));
      std::snprintf(quantity, sizeof quantity, "antinode %d envelope maximum range / 2H", n);
      rows.push_back(report_only(row(name, quantity, 1.0, std::nan(""), largest / two_h, 1.0)));
      std::snprintf(quantity, sizeof quantity, "antinode %d at distance from face / (n L/2)", n);
      rows.push_back(report_only(row(name, quantity, 1.0, std::nan(""), at / (n * 0.5 * wave.length), 1.0)));
    }
    ++n;
  }
  n = 0;
  for (const char* g : {"G1", "G3", "G5"}) {
    const double range = phase_averaged_range(time, column(gauges, std::string(g) + "_eta_m"), period, start, end);
    ValidationRow r = zero_row(name, std::string("node ") + g + " surface range / 2H", range / two_h, tol.node_range);
    rows.push_back(judge_envelope ? report_only(r) : r);
    if (judge_envelope) {
      const double linear = (0.25 + 0.5 * n) * wave.length;
      const auto [smallest, at] = envelope_extreme(envelope, linear, 0.25 * wave.length, false);
      char quantity[96];
      std::snprintf(quantity, sizeof quantity, "node %d envelope minimum range / 2H", n + 1);
      rows.push_back(zero_row(name, quantity, smallest / two_h, tol.node_range));
      std::snprintf(quantity, sizeof quantity, "node %d at distance from face / linear theory's", n + 1);
      rows.push_back(report_only(row(name, quantity, 1.0, std::nan(""), at / linear, 1.0)));
    }
    ++n;
  }
  rows.insert(rows.end(), incident.begin(), incident.end());
  return rows;
}

std::vector<ValidationRow> validate_long_standing_wave(const CaseConfig& config, const std::string& run_directory,
                                                       const WaveValidationTolerances& tol, bool quiet, bool reuse) {
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries gauges = read_run_probes(run_directory, "wave_gauges");
  const auto& time = gauges.columns.at(0);
  const double period = config.wavemaker.period_s, two_h = 2.0 * config.wavemaker.height_m;
  const std::string name = "standing wave, 40 periods (2.2)";
  std::vector<ValidationRow> rows;
  // Periods 10-20 and 30-40: whether the standing wave keeps its height as the run goes on.
  const double early_start = 10 * period, early_end = 20 * period, late_start = 30 * period, late_end = 40 * period;
  if (time.empty() || time.back() < late_end - 1e-9)
    throw std::runtime_error(run_directory + ": the 40-period case needs time.duration_s >= " +
                             std::to_string(late_end) + " s");
  // The antinodes' ranges: the envelope's maxima along the wave-gauge line where the preset has one
  // (the antinodes of the steep wave, wherever they lie), else the gauges G2, G4, G6.
  const FlumeLayout layout = flume_layout(config);
  const LinearWave wave = make_linear_wave(period, config.wavemaker.height_m, config.water.depth_m,
                                           config.physics.gravity_m_s2);
  auto antinode_ranges = [&](double start, double end) {
    std::vector<double> ranges;
    const Envelope envelope = gauge_line_envelope(config, gauges, layout.open_water_end_x, start, end, true);
    for (int n = 1; n <= 3; ++n) {
      if (!envelope.distance.empty())
        ranges.push_back(envelope_extreme(envelope, n * 0.5 * wave.length, 0.25 * wave.length, true).first);
      else
        ranges.push_back(mean_period_range(time, column(gauges, "G" + std::to_string(2 * n) + "_eta_m"), period, start, end));
    }
    return ranges;
  };
  const std::vector<double> early = antinode_ranges(early_start, early_end), late = antinode_ranges(late_start, late_end);
  double early_sum = 0.0, late_sum = 0.0;
  for (int n = 0; n < 3; ++n) {
    early_sum += early[n];
    late_sum += late[n];
    const std::string antinode = "antinode " + std::to_string(n + 1);
    ValidationRow r = row(name, antinode + " range, periods 30-40 / 10-20", 1.0, std::nan(""), late[n] / early[n],
                          tol.long_run_antinode);
    r.reference = "periods 10-20";
    rows.push_back(report_only(r));
    rows.push_back(report_only(row(name, antinode + " range periods 10-20 / 2H", 1.0, std::nan(""), early[n] / two_h, 1.0)));
  }
  ValidationRow mean = row(name, "mean antinode range, periods 30-40 / 10-20", 1.0, std::nan(""), late_sum / early_sum,
                           tol.long_run_antinode);
  mean.reference = "periods 10-20";
  rows.push_back(mean);
  // The water's area (energy.csv: under the free surface, paddle to caisson) over the last period
  // against the start, and the particles' volume sum.
  add_conservation_rows(rows, name, run_directory, late_end - period, late_end, tol);
  return rows;
}

std::vector<ValidationRow> validate_wall_pressure(const CaseConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tol, bool quiet, bool reuse,
                                                  std::vector<std::pair<double, double>>* reference) {
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries pressure = read_run_probes(run_directory, "pressure");
  const auto& time = pressure.columns.at(0);
  const LinearWave wave = make_linear_wave(config.wavemaker.period_s, config.wavemaker.height_m, config.water.depth_m,
                                           config.physics.gravity_m_s2);
  const double rho0 = config.physics.rest_density_kg_m3, d = config.water.depth_m;
  const double start = config.analysis.window_start_s, end = config.analysis.window_end_s;
  const std::string name = "wall pressure (paper 2.3)";
  const std::vector<std::pair<double, double>> paper = {{0.4, 0.94}, {0.2, 0.44}, {0.0, 0.31}};
  std::vector<ProbeSpec> pressure_probes;
  std::vector<double> heights;
  for (const auto& probe : config.probes)
    if (probe.kind == ProbeKind::pressure) {
      pressure_probes.push_back(probe);
      heights.push_back(probe.z_m);
    }
  // The standing wave the flume made at the face (the gauge nearest to it, within L/20), as the
  // phase-averaged range over the window. A steep train does not make a range of 2H there: the
  // incident and the reflected wave steepen each other (the note of stop 21: a higher-order
  // spectral model of the 2.3 train reflecting at a wall gives 1.055 x 2 H_I at the wall; this
  // flume reads 1.054 x 2 H_I at dp = 0.01 m). The pressure is judged against the exact standing
  // wave of the range the flume made, which tells a pressure error from a wave-height error.
  const FlumeLayout layout = flume_layout(config);
  auto from_face = [&](const ProbeSpec& probe) {
    std::string problem;
    return std::abs(probe_x(probe, layout, &problem) - layout.open_water_end_x);
  };
  const ProbeSpec* face_gauge = nullptr;
  for (const auto& probe : config.probes)
    if (probe.kind == ProbeKind::wave_gauge && from_face(probe) < wave.length / 20.0 &&
        (!face_gauge || from_face(probe) < from_face(*face_gauge)))
      face_gauge = &probe;
  double face_range = std::nan("");
  if (face_gauge) {
    const ProbeSeries gauges = read_run_probes(run_directory, "wave_gauges");
    face_range = phase_averaged_range(gauges.columns.at(0), column(gauges, face_gauge->name + "_eta_m"), wave.period,
                                      start, end);
  }
  const NonlinearWallPressure nonlinear = nonlinear_standing_wave_wall_pressure(wave, heights, rho0);
  const bool judge_measured_wave = std::isfinite(face_range) && face_range > 0.0;
  LinearWave measured_wave = wave;
  if (judge_measured_wave) measured_wave.height = 0.5 * face_range;
  const NonlinearWallPressure at_face =
      judge_measured_wave ? nonlinear_standing_wave_wall_pressure(measured_wave, heights, rho0) : nonlinear;
  std::vector<ValidationRow> rows;
  {
    // The pressures and the face gauge are measured at the face: after the standing wave formed
    // there, before the paddle's answer to the reflection arrives.
    const TimeWindow formed = standing_wave_window(wave_train_travel(config, layout, wave), 0.0, wave.length / 20.0);
    rows.push_back(window_row(name, config, {formed.start + front_margin(wave), formed.end - front_margin(wave)}));
  }
  if (reference)
    for (std::size_t m = 0; m < heights.size(); ++m) reference->emplace_back(heights[m], nonlinear.maximum_wave_pressure[m]);
  for (std::size_t m = 0; m < pressure_probes.size(); ++m) {
    const ProbeSpec& probe = pressure_probes[m];
    // Wave pressure: the probe's pressure less that of the model's still water at its height (as a
    // laboratory transducer is zeroed in still water). The weakly compressible column is 2 mm short
    // of d, so its still pressure is 15 Pa under rho0 g (d - z) at z = 0.2 m (equal at the bed, zero
    // at the still-water level); with rho0 g (d - z) that 15 Pa would count as wave pressure.
    std::vector<double> dynamic = column(pressure, probe.name + "_p_Pa");
    const double still_water = still_water_pressure(config, probe.z_m);
    for (double& p : dynamic) p -= still_water;
    // The largest value of the phase-averaged record's Fourier series up to the harmonics an octave
    // below the water column's lowest acoustic mode. Weakly compressible SPH rings in that mode
    // (c0 / 4d = 12.4 Hz here, 15 Pa at the bed at dp = 0.01 m) and the noise at higher frequencies
    // adds to each period's peak; phase averaging over five periods removes the unlocked noise
    // but not a mode this close to a harmonic of the wave.
    const int harmonics = acoustic_free_harmonics(config.sound_speed(), d, wave.period);
    const double ours = harmonic_series_maximum(time, dynamic, wave.period, start, end, harmonics) / 1000.0;
    const double theory = standing_wave_pressure_amplitude(wave, probe.z_m - d, rho0) / 1000.0;
    double paper_value = std::nan("");
    for (const auto& [z, v] : paper)
      if (std::abs(z - probe.z_m) < 1e-6) paper_value = v;
    char quantity[96];
    // Linear theory, the paper's reference: reported, not judged. At the wall the 2.3 wave has
    // k a = 0.43, far outside linear theory (its maxima are 21-34 % above the exact answer below).
    std::snprintf(quantity, sizeof quantity, "max wave pressure z=%.1f m (linear, kPa)", probe.z_m);
    ValidationRow linear = row(name, quantity, theory, paper_value, ours, tol.pressure);
    rows.push_back(report_only(linear));
    // The standing wave linear theory assumes (wall range 2H, period T) without the small-amplitude
    // assumption: fully nonlinear potential flow. Judged where no gauge measured the face's range.
    const double exact = nonlinear.maximum_wave_pressure[m] / 1000.0;
    std::snprintf(quantity, sizeof quantity, "max wave pressure z=%.1f m (fully nonlinear, range 2H, kPa)", probe.z_m);
    ValidationRow e = row(name, quantity, exact, std::nan(""), ours, tol.nonlinear_pressure);
    e.reference = "fully nonlinear potential flow";
    rows.push_back(judge_measured_wave ? report_only(e) : e);
    if (judge_measured_wave) {
      // The exact standing wave of the range the flume made at its face: the judged pressure.
      std::snprintf(quantity, sizeof quantity, "max wave pressure z=%.1f m (fully nonlinear, face's range, kPa)",
                    probe.z_m);
      ValidationRow f = row(name, quantity, at_face.maximum_wave_pressure[m] / 1000.0, std::nan(""), ours,
                            tol.nonlinear_pressure);
      f.reference = "fully nonlinear potential flow";
      rows.push_back(f);
    }
    // Second-order theory (Longuet-Higgins 1950): close to the nonlinear answer at depth, where its
    // double-frequency pressure does not decay; at the still-water level, 0.1 m under the crest, the
    // Stokes expansion no longer converges. Reported, not judged.
    if (probe.z_m <= d + 1e-12) {
      const double second_order =
          standing_wave_wall_pressure_second_order(wave, std::min(0.0, probe.z_m - d), rho0).maximum / 1000.0;
      std::snprintf(quantity, sizeof quantity, "max wave pressure z=%.1f m (2nd order, kPa)", probe.z_m);
      ValidationRow r = row(name, quantity, second_order, std::nan(""), ours, 1.0);
      r.reference = "second-order theory";
      rows.push_back(report_only(r));
    }
    // At the still-water level, the pressure engineers design caissons for: Goda's p1, fitted to
    // laboratory measurements. It lies below the linear amplitude because a steep standing crest
    // decelerates (about w^2 eta = 0.4 g at the wall here) and so weighs less than rho g eta.
    // Reported, not judged: a design formula fitted with a margin, not an exact solution.
    if (std::abs(probe.z_m - d) < 1e-9) {
      const double goda = goda_wave_pressure(wave, rho0).still_water_level / 1000.0;
      std::snprintf(quantity, sizeof quantity, "max wave pressure z=%.1f m (Goda 1974 p1, kPa)", probe.z_m);
      ValidationRow r = row(name, quantity, goda, std::nan(""), ours, 1.0);
      r.reference = "Goda (1974) design formula";
      rows.push_back(report_only(r));
    }
  }
  // The face gauge's range itself (above), reported against linear theory's 2H.
  if (face_gauge) {
    ValidationRow r = row(name, "surface range at the face (" + face_gauge->name + ", phase-averaged) / 2H", 1.0,
                          std::nan(""), face_range / (2.0 * wave.height), 1.0);
    r.reference = "theory: full reflection";
    rows.push_back(report_only(r));
  }
  add_incident_rows(rows, name, config, run_directory, tol);
  return rows;
}

std::vector<ValidationRow> validate_progressive_wave(const CaseConfig& config, const std::string& run_directory,
                                                     const WaveValidationTolerances& tol, bool quiet, bool reuse) {
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries gauges = read_run_probes(run_directory, "wave_gauges");
  const auto& time = gauges.columns.at(0);
  const double period = config.wavemaker.period_s, target = config.wavemaker.height_m;
  const double start = config.analysis.window_start_s, end = config.analysis.window_end_s;
  const std::string name = "progressive wave (2.2 waves, beach)";
  const FlumeLayout layout = flume_layout(config);
  std::vector<ValidationRow> rows;
  std::vector<double> xs, heights;
  for (const auto& probe : config.probes) {
    if (probe.kind != ProbeKind::wave_gauge) continue;
    const double height = phase_averaged_range(time, column(gauges, probe.name + "_eta_m"), period, start, end);
    std::string problem;
    const double x = probe_x(probe, layout, &problem);
    xs.push_back(x);
    heights.push_back(height);
    char quantity[96];
    std::snprintf(quantity, sizeof quantity, "wave height at x=%.2f m / H", x);
    ValidationRow r = row(name, quantity, 1.0, std::nan(""), height / target, tol.incident_height);
    // Judged at the first gauge (what the paddle makes); further on the loss is judged per metre below.
    if (xs.size() > 1) report_only(r);
    rows.push_back(r);
  }
  if (xs.empty()) throw std::runtime_error(config.case_info.name + ": the progressive-wave case declares no wave gauge");
  char quantity[96];
  std::snprintf(quantity, sizeof quantity, "wave-height decay per metre (x=%.2f-%.2f m)",
                *std::min_element(xs.begin(), xs.end()), *std::max_element(xs.begin(), xs.end()));
  rows.push_back(zero_row(name, quantity, height_decay_per_metre(xs, heights), tol.progressive_decay_per_metre));
  return rows;
}

}  // namespace flumelab
