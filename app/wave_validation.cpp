// Wave validation cases of the paper (sections 2.2, 2.3) measured from probe series only.
#include "app/wave_validation.hpp"

#include "app/case_runner.hpp"
#include "app/commands.hpp"
#include "app/preset_file.hpp"
#include "app/probe_series.hpp"
#include "app/reflection_report.hpp"
#include "app/run_directory.hpp"

#include "engine/case_setup.hpp"
#include "engine/goda_wave_pressure.hpp"
#include "engine/linear_wave_theory.hpp"
#include "engine/nonlinear_standing_wave.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>

namespace flumelab {

namespace {

template <class Reduce>
double mean_over_periods(const std::vector<double>& time, const std::vector<double>& values, double period,
                         double start, double end, Reduce&& reduce) {
  const int periods = static_cast<int>(std::floor((end - start) / period + 1e-9));
  if (periods < 1) return std::numeric_limits<double>::quiet_NaN();
  double total = 0.0;
  for (int p = 0; p < periods; ++p) {
    const double a = start + p * period, b = a + period;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < time.size(); ++k) {
      if (time[k] < a - 1e-9 || time[k] >= b - 1e-9 || !std::isfinite(values[k])) continue;
      lo = std::min(lo, values[k]);
      hi = std::max(hi, values[k]);
    }
    total += reduce(lo, hi);
  }
  return total / periods;
}

// Runs the case into run_directory (replacing what is there), or with `reuse` keeps a finished run
// already there whose preset.toml is exactly the preset this validation would run.
void run_or_reuse(const SimulationConfig& config, const std::string& run_directory, bool quiet, bool reuse) {
  if (reuse && run_finished(run_directory) && read_run_file(run_directory, "preset.toml") == write_preset(config)) {
    if (!quiet) std::fprintf(stderr, "flumelab validate: analysing the finished run in %s\n", run_directory.c_str());
    return;
  }
  run_case(config, run_directory, quiet, true, apply_thread_count(0));  // the threads validate runs on
}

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

void add_incident_rows(std::vector<ValidationRow>& rows, const std::string& name, const SimulationConfig& config,
                       const std::string& run_directory, const WaveValidationTolerances& tol) {
  const double start = config.analysis.window_start_s, end = config.analysis.window_end_s;
  const ReflectionReport a = analyze_reflection(run_directory, config, {"A1", "A2"}, start, end);
  const ReflectionReport b = analyze_reflection(run_directory, config, {"B1", "B2"}, start, end);
  const double target = config.wavemaker.height_m;
  rows.push_back(row(name, "incident H (Goda-Suzuki, A1-A2) / H", 1.0, std::nan(""),
                     a.two_gauge.incident_height / target, tol.incident_height));
  const double distance = config.probes.empty() ? 1.0 : (b.gauge_x[0] - a.gauge_x[0]);
  const double decay = (a.two_gauge.incident_height - b.two_gauge.incident_height) / a.two_gauge.incident_height /
                       distance;
  rows.push_back(zero_row(name, "incident-height decay per metre (A -> B)", decay, tol.decay_per_metre));
  ValidationRow k = row(name, "reflection coefficient K_r (A1-A2)", 1.0, std::nan(""), a.two_gauge.reflection_coefficient,
                        1.0);
  k.pass = true;  // reported, not judged: the solid caisson reflects fully in theory
  rows.push_back(k);
}

}  // namespace

double mean_period_range(const std::vector<double>& time, const std::vector<double>& values, double period,
                         double start, double end) {
  return mean_over_periods(time, values, period, start, end, [](double lo, double hi) { return hi - lo; });
}

std::vector<double> phase_averaged_record(const std::vector<double>& time, const std::vector<double>& values,
                                          double period, double start, double end) {
  const int periods = static_cast<int>(std::floor((end - start) / period + 1e-9));
  const std::size_t n = std::min(time.size(), values.size());
  if (periods < 1 || n < 2) return {};
  const double interval = (time[n - 1] - time[0]) / (n - 1);
  const int phases = std::max(2, static_cast<int>(std::lround(period / interval)));
  // Linear interpolation at t; NaN outside the record.
  auto value_at = [&](double t) {
    const auto upper = std::lower_bound(time.begin(), time.begin() + n, t - 1e-9);
    if (upper == time.begin() + n) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t k = static_cast<std::size_t>(upper - time.begin());
    if (std::abs(time[k] - t) < 1e-9) return values[k];
    if (k == 0) return std::numeric_limits<double>::quiet_NaN();
    const double f = (t - time[k - 1]) / (time[k] - time[k - 1]);
    return (1.0 - f) * values[k - 1] + f * values[k];
  };
  std::vector<double> average(phases, 0.0);
  for (int j = 0; j < phases; ++j) {
    for (int p = 0; p < periods; ++p) average[j] += value_at(start + p * period + j * period / phases) / periods;
    if (!std::isfinite(average[j])) return {};
  }
  return average;
}

double phase_averaged_maximum(const std::vector<double>& time, const std::vector<double>& values, double period,
                              double start, double end) {
  const std::vector<double> average = phase_averaged_record(time, values, period, start, end);
  if (average.empty()) return std::numeric_limits<double>::quiet_NaN();
  return *std::max_element(average.begin(), average.end());
}

double harmonic_series_maximum(const std::vector<double>& time, const std::vector<double>& values, double period,
                               double start, double end, int harmonics) {
  const std::vector<double> average = phase_averaged_record(time, values, period, start, end);
  const int phases = static_cast<int>(average.size());
  if (phases == 0 || harmonics < 1) return std::numeric_limits<double>::quiet_NaN();
  const int kept = std::min(harmonics, (phases - 1) / 2);
  std::vector<double> cosine(kept + 1, 0.0), sine(kept + 1, 0.0);
  for (int n = 0; n <= kept; ++n)
    for (int j = 0; j < phases; ++j) {
      const double angle = 2.0 * M_PI * n * j / phases;
      cosine[n] += average[j] * std::cos(angle) * (n == 0 ? 1.0 : 2.0) / phases;
      sine[n] += average[j] * std::sin(angle) * 2.0 / phases;
    }
  auto series = [&](double phase) {  // phase in [0, 1) of the period
    double value = cosine[0];
    for (int n = 1; n <= kept; ++n)
      value += cosine[n] * std::cos(2.0 * M_PI * n * phase) + sine[n] * std::sin(2.0 * M_PI * n * phase);
    return value;
  };
  // The grid's largest point, then the vertex of the parabola through it and its neighbours.
  const int points = 16 * phases;
  int best = 0;
  for (int j = 1; j < points; ++j)
    if (series(static_cast<double>(j) / points) > series(static_cast<double>(best) / points)) best = j;
  const double step = 1.0 / points, centre = best * step;
  const double left = series(centre - step), middle = series(centre), right = series(centre + step);
  const double curvature = left - 2.0 * middle + right;
  const double offset = curvature < 0.0 ? 0.5 * (left - right) / curvature : 0.0;
  return std::max(middle, series(centre + offset * step));
}

int acoustic_free_harmonics(double sound_speed, double depth, double period) {
  const double lowest_acoustic = sound_speed / (4.0 * depth);  // Hz: quarter-wave mode, rigid bed, free surface
  return std::max(3, static_cast<int>(std::floor(0.5 * lowest_acoustic * period + 1e-9)));
}

std::vector<ValidationRow> validate_standing_wave(const SimulationConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tol, bool quiet, bool reuse) {
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries gauges = read_probe_csv(run_directory + "/probes/wave_gauges.csv");
  const auto& time = gauges.columns.at(0);
  const double period = config.wavemaker.period_s, two_h = 2.0 * config.wavemaker.height_m;
  const double start = config.analysis.window_start_s, end = config.analysis.window_end_s;
  const std::string name = "standing wave (paper 2.2)";
  std::vector<ValidationRow> rows;
  for (const char* g : {"G2", "G4", "G6"}) {
    const double range = mean_period_range(time, column(gauges, std::string(g) + "_eta_m"), period, start, end);
    rows.push_back(row(name, std::string("antinode ") + g + " surface range (m)", two_h,
                       std::string(g) == "G2" ? 0.158 : std::nan(""), range, tol.antinode_range));
  }
  for (const char* g : {"G1", "G3", "G5"}) {
    const double range = mean_period_range(time, column(gauges, std::string(g) + "_eta_m"), period, start, end);
    ValidationRow r;
    r.case_name = name;
    r.quantity = std::string("node ") + g + " surface range / 2H";
    r.reference = "theory 0";
    r.theory = 0.0;
    r.paper = std::nan("");
    r.ours = range / two_h;
    r.error = r.ours;
    r.tolerance = tol.node_range;
    r.pass = std::isfinite(r.ours) && r.ours < tol.node_range;
    rows.push_back(r);
  }
  add_incident_rows(rows, name, config, run_directory, tol);
  return rows;
}

std::vector<ValidationRow> validate_wall_pressure(const SimulationConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tol, bool quiet, bool reuse,
                                                  std::vector<std::pair<double, double>>* reference) {
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries pressure = read_probe_csv(run_directory + "/probes/pressure.csv");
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
    if (probe.kind == "pressure") {
      pressure_probes.push_back(probe);
      heights.push_back(probe.z_m);
    }
  const NonlinearWallPressure nonlinear = nonlinear_standing_wave_wall_pressure(wave, heights, rho0);
  if (reference)
    for (std::size_t m = 0; m < heights.size(); ++m) reference->emplace_back(heights[m], nonlinear.maximum_wave_pressure[m]);
  std::vector<ValidationRow> rows;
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
    std::snprintf(quantity, sizeof quantity, "max wave pressure z=%.1f m (kPa)", probe.z_m);
    rows.push_back(row(name, quantity, theory, paper_value, ours, tol.pressure));
    // The same standing wave (wall range 2H, period T) without the small-amplitude assumption:
    // fully nonlinear potential flow, the exact inviscid answer the SPH should reproduce.
    const double exact = nonlinear.maximum_wave_pressure[m] / 1000.0;
    std::snprintf(quantity, sizeof quantity, "max wave pressure z=%.1f m (fully nonlinear, kPa)", probe.z_m);
    ValidationRow e = row(name, quantity, exact, std::nan(""), ours, tol.nonlinear_pressure);
    e.reference = "fully nonlinear potential flow";
    rows.push_back(e);
    // Second-order theory (Longuet-Higgins 1950): close to the nonlinear answer at depth, where its
    // double-frequency pressure does not decay; at the still-water level, 0.1 m under the crest, the
    // Stokes expansion no longer converges. Reported, not judged.
    if (probe.z_m <= d + 1e-12) {
      const double second_order =
          standing_wave_wall_pressure_second_order(wave, std::min(0.0, probe.z_m - d), rho0).maximum / 1000.0;
      std::snprintf(quantity, sizeof quantity, "max wave pressure z=%.1f m (2nd order, kPa)", probe.z_m);
      ValidationRow r = row(name, quantity, second_order, std::nan(""), ours, 1.0);
      r.reference = "second-order theory";
      r.pass = std::isfinite(ours);
      rows.push_back(r);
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
      r.pass = std::isfinite(ours);
      rows.push_back(r);
    }
  }
  // The standing wave the flume made at the face (the gauge nearest to it, within L/20): the
  // references assume a range of 2H there. Reported, not judged: it tells a pressure error from a
  // wave-height error.
  auto from_face = [&](const ProbeSpec& probe) { return std::abs(probe.x_m - config.water_end_x()); };
  const ProbeSpec* face_gauge = nullptr;
  for (const auto& probe : config.probes)
    if (probe.kind == "wave-gauge" && from_face(probe) < wave.length / 20.0 &&
        (!face_gauge || from_face(probe) < from_face(*face_gauge)))
      face_gauge = &probe;
  if (face_gauge) {
    const ProbeSeries gauges = read_probe_csv(run_directory + "/probes/wave_gauges.csv");
    const std::vector<double> average = phase_averaged_record(gauges.columns.at(0),
                                                              column(gauges, face_gauge->name + "_eta_m"), wave.period,
                                                              start, end);
    const double range = average.empty() ? std::nan("")
                                          : *std::max_element(average.begin(), average.end()) -
                                                *std::min_element(average.begin(), average.end());
    ValidationRow r = row(name, "surface range at the face (" + face_gauge->name + ", phase-averaged) / 2H", 1.0,
                          std::nan(""), range / (2.0 * wave.height), 1.0);
    r.reference = "theory: full reflection";
    r.pass = std::isfinite(r.ours);
    rows.push_back(r);
  }
  add_incident_rows(rows, name, config, run_directory, tol);
  return rows;
}

double height_decay_per_metre(const std::vector<double>& x, const std::vector<double>& height) {
  const std::size_t n = std::min(x.size(), height.size());
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  double mx = 0.0, mh = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += x[k] / n;
    mh += height[k] / n;
  }
  double sxx = 0.0, sxh = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxh += (x[k] - mx) * (height[k] - mh);
  }
  if (sxx <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double slope = sxh / sxx;
  const double first = *std::min_element(x.begin(), x.begin() + n);
  return -slope / (mh + slope * (first - mx));
}

std::vector<ValidationRow> validate_progressive_wave(const SimulationConfig& config, const std::string& run_directory,
                                                     const WaveValidationTolerances& tol, bool quiet, bool reuse) {
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries gauges = read_probe_csv(run_directory + "/probes/wave_gauges.csv");
  const auto& time = gauges.columns.at(0);
  const double period = config.wavemaker.period_s, target = config.wavemaker.height_m;
  const double start = config.analysis.window_start_s, end = config.analysis.window_end_s;
  const std::string name = "progressive wave (2.2 waves, beach)";
  std::vector<ValidationRow> rows;
  std::vector<double> xs, heights;
  for (const auto& probe : config.probes) {
    if (probe.kind != "wave-gauge") continue;
    const double height = mean_period_range(time, column(gauges, probe.name + "_eta_m"), period, start, end);
    xs.push_back(probe.x_m);
    heights.push_back(height);
    char quantity[96];
    std::snprintf(quantity, sizeof quantity, "wave height at x=%.2f m / H", probe.x_m);
    ValidationRow r = row(name, quantity, 1.0, std::nan(""), height / target, tol.incident_height);
    // Judged at the first gauge (what the paddle makes); further on the loss is judged per metre below.
    if (xs.size() > 1) {
      r.tolerance = 1.0;
      r.pass = std::isfinite(r.ours);
    }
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
