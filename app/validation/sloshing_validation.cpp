// The section-2.2 standing wave in a closed tank against fully nonlinear potential flow (Chern,
// Borthwick & Eatock Taylor 1999), over five periods and over forty.
#include "app/validation/wave_validation.hpp"

#include "app/case/flume_case.hpp"
#include "app/case/flume_layout.hpp"
#include "app/case/parameters.hpp"
#include "app/case/probe_series.hpp"
#include "app/case/run_directory.hpp"
#include "app/case/run_file.hpp"
#include "app/validation/validation_rows.hpp"
#include "engine/analysis/record_statistics.hpp"
#include "engine/waves/nonlinear_standing_wave.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flumelab {

using namespace validation_rows;

namespace {

// A standing-wave record's periods: the mean period and mean crest-to-trough range of `periods`
// whole periods between up-crossings of the record's mean, after the first `skip`, and the mean crest.
struct PeriodStatistics {
  double period = std::nan(""), range = std::nan(""), crest = std::nan("");
  double first_crossing = std::nan("");  // s, where the first whole period starts
  int periods = 0;
};

PeriodStatistics period_statistics(const std::vector<double>& time, const std::vector<double>& values, int periods,
                                   int skip = 0) {
  PeriodStatistics p;
  double mean = 0.0;
  for (const double v : values) mean += v / static_cast<double>(values.size());
  const std::vector<UpCrossing> crossings = up_crossings(time, values, mean);
  const int whole = std::min(periods, static_cast<int>(crossings.size()) - 1 - skip);
  if (whole < 1) return p;
  double range = 0.0, crest = 0.0;
  for (int w = skip; w < skip + whole; ++w) {
    // The samples of one period: from the first at or after its up-crossing to the next one's.
    const auto first = values.begin() + static_cast<std::ptrdiff_t>(crossings[w].index);
    const auto last = values.begin() + static_cast<std::ptrdiff_t>(crossings[w + 1].index);
    const auto [low, high] = std::minmax_element(first, last);
    range += (*high - *low) / whole;
    crest += (*high - mean) / whole;
  }
  p.period = (crossings[skip + whole].time - crossings[skip].time) / whole;
  p.first_crossing = crossings[skip].time;
  p.range = range;
  p.crest = crest;
  p.periods = whole;
  return p;
}

void check_sloshing_case(const CaseConfig& config) {
  if (!(config.water.sloshing_velocity_m_s > 0.0) || config.wavemaker.type != WavemakerType::none)
    throw std::runtime_error(config.case_info.name + ": the sloshing case needs water.sloshing_velocity_m_s > 0 and no wavemaker");
}

// The SPH tank's start in fully nonlinear potential flow: the tank's length on the lattice, the
// preset's depth and first-mode velocity (the caller adds the gauges where the SPH's are).
NonlinearTankSetup sloshing_reference_setup(const CaseConfig& config, const FlumeLayout& layout) {
  NonlinearTankSetup setup;
  setup.length = layout.tank_end_x;
  setup.depth = config.water.depth_m;
  setup.gravity = config.physics.gravity_m_s2;
  setup.density = config.physics.rest_density_kg_m3;
  setup.initial_velocity = config.water.sloshing_velocity_m_s;
  setup.x_modes = 24;  // as the wall-pressure reference: spectrally converged for the 2.2 wave
  setup.sigma_modes = 12;
  setup.steps_per_period = 200;
  return setup;
}

}  // namespace

std::vector<ValidationRow> validate_sloshing_tank(const CaseConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tol, bool quiet, bool reuse) {
  check_sloshing_case(config);
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries gauges = read_run_probes(run_directory, "wave_gauges");
  const auto& time = gauges.columns.at(0);
  const FlumeLayout layout = flume_layout(config);
  NonlinearTankSetup setup = sloshing_reference_setup(config, layout);
  std::vector<const ProbeSpec*> probes, pressure_probes;
  std::vector<double> heights;
  for (const ProbeSpec& probe : config.probes)
    if (probe.kind == ProbeKind::wave_gauge) {
      probes.push_back(&probe);
      setup.gauge_positions.push_back(gauge_x(config, layout, probe.name));
    } else if (probe.kind == ProbeKind::pressure) {
      pressure_probes.push_back(&probe);  // on the right wall's face, where the reference has them
      heights.push_back(probe.z_m);
    }
  if (probes.empty()) throw std::runtime_error(config.case_info.name + ": the sloshing case declares no wave gauge");
  const NonlinearTankRecord exact =
      simulate_nonlinear_tank(setup, heights, config.time.duration_s, config.time.output_interval_s);
  const double linear_period = exact.linear_period;
  const int periods = static_cast<int>(std::floor(config.time.duration_s / linear_period)) - 1;
  const std::string name = "standing wave in a closed tank (2.2)";
  std::vector<ValidationRow> rows;
  std::vector<PeriodStatistics> sph_periods, reference_periods;  // per gauge
  for (std::size_t g = 0; g < probes.size(); ++g) {
    sph_periods.push_back(period_statistics(time, column(gauges, probes[g]->name + "_eta_m"), periods));
    reference_periods.push_back(period_statistics(exact.time, exact.gauge_elevation[g], periods));
    const PeriodStatistics& sph = sph_periods.back();
    const PeriodStatistics& reference = reference_periods.back();
    char quantity[128];
    const double distance = layout.tank_end_x - setup.gauge_positions[g];
    // Near a wall (an antinode) the range and period are judged; at the centre (the node) the
    // range is the double-frequency part, reported.
    const bool antinode = distance < 0.25 * layout.tank_end_x;
    std::snprintf(quantity, sizeof quantity, "%s (%.3f m from the right wall) surface range, periods 1-%d (m)",
                  probes[g]->name.c_str(), distance, sph.periods);
    ValidationRow r = row(name, quantity, reference.range, std::nan(""), sph.range, tol.antinode_range);
    r.reference = "fully nonlinear potential flow";
    rows.push_back(antinode ? r : report_only(r));
    if (!antinode) continue;
    std::snprintf(quantity, sizeof quantity, "%s mean crest above the mean level (m)", probes[g]->name.c_str());
    ValidationRow c = row(name, quantity, reference.crest, std::nan(""), sph.crest, 1.0);
    c.reference = "fully nonlinear potential flow";
    rows.push_back(report_only(c));
    std::snprintf(quantity, sizeof quantity, "%s period (up-crossings) (s)", probes[g]->name.c_str());
    ValidationRow t = row(name, quantity, reference.period, std::nan(""), sph.period, tol.sloshing_period);
    t.reference = "fully nonlinear potential flow";
    rows.push_back(t);
  }
  // The wave pressure on the right wall (less the still water's at each height, as in the 2.3
  // case), each record over its own whole periods of the wall gauge. Judged: the largest value of
  // the phase-averaged record after a moving average over the water column's acoustic period
  // 4 d / c0, the same for both records. It removes the weakly compressible column's standing
  // acoustic modes, and its positive kernel does not overshoot where the record has a kink: at the
  // still-water level the wall is dry half of each period, the record is zero there, and the
  // acoustic-free harmonic series (what the flume's p_swl reports; reported here) overshoots those
  // kinks, the reference's by 24 Pa more with 4 harmonics than with 9 (stop 36).
  if (!pressure_probes.empty()) {
    const ProbeSeries pressure = read_run_probes(run_directory, "pressure");
    const PeriodStatistics& sph = sph_periods.front();  // the first gauge's periods
    const PeriodStatistics& reference = reference_periods.front();
    const int harmonics = acoustic_free_harmonics(config.sound_speed(), config.water.depth_m, reference.period);
    const double window = acoustic_period(config.sound_speed(), config.water.depth_m);
    for (std::size_t m = 0; m < pressure_probes.size(); ++m) {
      std::vector<double> wave_pressure = column(pressure, pressure_probes[m]->name + "_p_Pa");
      const double still_water = still_water_pressure(config, pressure_probes[m]->z_m);
      for (double& p : wave_pressure) p -= still_water;
      const std::vector<double>& pressure_time = pressure.columns.at(0);
      const double sph_start = sph.first_crossing, sph_end = sph.first_crossing + sph.periods * sph.period;
      const double exact_start = reference.first_crossing;
      const double exact_end = reference.first_crossing + reference.periods * reference.period;
      const double ours = phase_averaged_maximum(pressure_time, moving_average(pressure_time, wave_pressure, window),
                                                 sph.period, sph_start, sph_end);
      const double exact_maximum =
          phase_averaged_maximum(exact.time, moving_average(exact.time, exact.right_wall_pressure[m], window),
                                 reference.period, exact_start, exact_end);
      char quantity[160];
      std::snprintf(quantity, sizeof quantity,
                    "max wave pressure on the wall z=%.2f m, mean over the acoustic period %.3f s (kPa)",
                    pressure_probes[m]->z_m, window);
      ValidationRow r =
          row(name, quantity, exact_maximum / 1000.0, std::nan(""), ours / 1000.0, tol.nonlinear_pressure);
      r.reference = "fully nonlinear potential flow";
      rows.push_back(r);
      const double series =
          harmonic_series_maximum(pressure_time, wave_pressure, sph.period, sph_start, sph_end, harmonics);
      const double exact_series = harmonic_series_maximum(exact.time, exact.right_wall_pressure[m], reference.period,
                                                          exact_start, exact_end, harmonics);
      std::snprintf(quantity, sizeof quantity, "max wave pressure on the wall z=%.2f m, first %d harmonics (kPa)",
                    pressure_probes[m]->z_m, harmonics);
      ValidationRow h =
          row(name, quantity, exact_series / 1000.0, std::nan(""), series / 1000.0, tol.nonlinear_pressure);
      h.reference = "fully nonlinear potential flow";
      rows.push_back(report_only(h));
    }
  }
  return rows;
}

std::vector<ValidationRow> validate_long_sloshing_tank(const CaseConfig& config, const std::string& run_directory,
                                                       const WaveValidationTolerances& tol, bool quiet, bool reuse) {
  check_sloshing_case(config);
  const FlumeLayout layout = flume_layout(config);
  NonlinearTankSetup setup = sloshing_reference_setup(config, layout);
  // The antinode: the first wave gauge within a quarter of the tank of the right wall.
  const ProbeSpec* gauge = nullptr;
  for (const ProbeSpec& probe : config.probes)
    if (!gauge && probe.kind == ProbeKind::wave_gauge &&
        layout.tank_end_x - gauge_x(config, layout, probe.name) < 0.25 * layout.tank_end_x)
      gauge = &probe;
  if (!gauge)
    throw std::runtime_error(config.case_info.name + ": the 40-period sloshing case needs a wave gauge within " +
                             format_number(0.25 * layout.tank_end_x) + " m of the right wall");
  const double linear_period = first_mode_linear_period(setup);
  if (config.time.duration_s < 41.0 * linear_period)
    throw std::runtime_error(config.case_info.name + ": the 40-period sloshing case needs time.duration_s >= " +
                             format_number(41.0 * linear_period) + " s (41 periods of " + format_number(linear_period) +
                             " s)");
  run_or_reuse(config, run_directory, quiet, reuse);
  const ProbeSeries gauges = read_run_probes(run_directory, "wave_gauges");
  const std::vector<double>& sph_eta = column(gauges, gauge->name + "_eta_m");
  setup.gauge_positions = {gauge_x(config, layout, gauge->name)};
  const NonlinearTankRecord exact = simulate_nonlinear_tank(setup, {}, config.time.duration_s, config.time.output_interval_s);
  const std::string name = "standing wave in a closed tank, 40 periods (2.2)";
  // Periods 10-20 and 30-40 (ten whole periods each, after the first 10 and 30 up-crossings): the
  // inviscid reference keeps its range (its free higher modes make periods alternate by about 2 %),
  // so what the SPH's ratio lacks of the reference's is the scheme's own loss, with no paddle,
  // absorber or reflection feeding the wave.
  const PeriodStatistics sph_early = period_statistics(gauges.columns.at(0), sph_eta, 10, 10);
  const PeriodStatistics sph_late = period_statistics(gauges.columns.at(0), sph_eta, 10, 30);
  const PeriodStatistics exact_early = period_statistics(exact.time, exact.gauge_elevation[0], 10, 10);
  const PeriodStatistics exact_late = period_statistics(exact.time, exact.gauge_elevation[0], 10, 30);
  if (exact_late.periods < 10)  // the inviscid reference keeps its wave: a bug, not a result
    throw std::runtime_error(config.case_info.name + ": the reference has fewer than 40 whole periods at gauge " +
                             gauge->name);
  // A wave the scheme has lost (or whose mean level has sunk below the record's mean, as with CSPM
  // in the continuity equation) has no ten whole periods after its 30th up-crossing: its late rows
  // are not measured and the judged ratio fails, beside every other case's rows.
  const bool late_measured = sph_late.periods >= 10;
  if (!late_measured)
    std::fprintf(stderr,
                 "flumelab validate: %s: gauge %s has %d of 10 whole periods after its 30th up-crossing; the rows "
                 "of periods 30-40 are not measured and their ratio fails\n",
                 run_directory.c_str(), gauge->name.c_str(), std::max(sph_late.periods, 0));
  const double late_range = late_measured ? sph_late.range : std::nan("");
  std::vector<ValidationRow> rows;
  char where_text[64];
  std::snprintf(where_text, sizeof where_text, "%s (%.3f m from the right wall)", gauge->name.c_str(),
                layout.tank_end_x - setup.gauge_positions[0]);
  const std::string where = where_text;
  ValidationRow early = row(name, where + " surface range, periods 10-20 (m)", exact_early.range, std::nan(""),
                            sph_early.range, tol.antinode_range);
  early.reference = "fully nonlinear potential flow";
  rows.push_back(report_only(early));
  ValidationRow late = row(name, where + " surface range, periods 30-40 (m)", exact_late.range,
                           std::nan(""), late_range, tol.antinode_range);
  late.reference = "fully nonlinear potential flow";
  rows.push_back(report_only(late));
  ValidationRow ratio = row(name, where + " range, periods 30-40 / 10-20",
                            exact_late.range / exact_early.range, std::nan(""), late_range / sph_early.range,
                            tol.long_run_antinode);
  ratio.reference = "fully nonlinear potential flow";
  rows.push_back(ratio);
  // Reported: a standing wave's period depends on its height, so a wave that lost height has its period.
  ValidationRow period = row(name, where + " period, periods 30-40 (s)", exact_late.period,
                             std::nan(""), late_measured ? sph_late.period : std::nan(""), tol.sloshing_period);
  period.reference = "fully nonlinear potential flow";
  rows.push_back(report_only(period));
  add_conservation_rows(rows, name, run_directory, config.time.duration_s - linear_period, config.time.duration_s, tol);
  return rows;
}

}  // namespace flumelab
