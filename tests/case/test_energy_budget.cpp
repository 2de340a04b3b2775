// Tier 2 invariant: the energy budget of a sloshing tank (first mode, 1.0 m x 0.4 m). With
// viscosity off the dynamic energy (kinetic + potential + internal, less the same tank at rest)
// is conserved up to the scheme's own numerical dissipation; artificial viscosity only ever
// removes energy, and what it removes is what the budget's dissipation term records. The CSPM
// correction of the momentum equation (Chen, Beraun & Carney 1999) breaks the pairwise
// antisymmetry that makes the semi-discrete scheme conserve energy, so with it the budget swings
// by a few per cent within a period; without it the scheme may only lose energy.
#include "app/case/preset_file.hpp"
#include "app/validation/validation_cases.hpp"
#include "app/case/energy_series.hpp"
#include "app/case/flume_case.hpp"
#include "engine/sph/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

using namespace flumelab;

namespace {

struct EnergySample {
  double time;
  EnergyBudget budget;
};

std::vector<EnergySample> run_tank(CaseConfig config, double duration, double interval) {
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  std::vector<EnergySample> samples{{0.0, simulation.energy()}};
  for (double t = interval; t < duration + 1e-9; t += interval) {
    while (simulation.time() < t - 1e-12) simulation.step(t);
    samples.push_back({simulation.time(), simulation.energy()});
  }
  return samples;
}

CaseConfig sloshing_config(double velocity, double alpha, KernelCorrection correction) {
  CaseConfig config = load_preset(preset_directory() + "/hydrostatic.toml");
  config.sph.dp_m = 0.02;
  config.water.sloshing_velocity_m_s = velocity;
  config.sph.artificial_viscosity_alpha = alpha;
  config.sph.kernel_correction = correction;
  return config;
}

// The energy exchange's rates integrated over the steps to `until` (rectangle rule, rates at each
// step's end), with the worst per-step share of the plain pair identity and of CSPM's part.
struct ExchangeIntegral {
  double integral = 0.0, correction = 0.0, walls = 0.0, dissipation = 0.0;
  double worst_identity = 0.0, worst_correction = 0.0;
  double peak_kinetic = 0.0;  // the largest kinetic energy at a step's end
};

// The energy.csv row EnergySeriesWriter writes for the case's present state, by column name.
std::map<std::string, double> energy_csv_row(const FlumeCase& flume) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("flumelab-energy-row-" + std::to_string(::getpid()) + ".csv")).string();
  {
    EnergySeriesWriter writer(path, flume);
    writer.on_output(flume.simulation(), 0);
  }
  std::ifstream in(path);
  std::string header, values;
  std::getline(in, header);
  std::getline(in, values);
  std::filesystem::remove(path);
  std::stringstream names(header), numbers(values);
  std::map<std::string, double> row;
  std::string name, number;
  while (std::getline(names, name, ',') && std::getline(numbers, number, ',')) row[name] = std::stod(number);
  return row;
}

ExchangeIntegral integrate_exchange(Simulation& simulation, double until) {
  ExchangeIntegral r;
  while (simulation.time() < until - 1e-12) {
    const double dt = simulation.step(until);
    const EnergyExchange e = simulation.energy_exchange();
    const double scale = std::abs(e.plain_fluid_pressure_power) + std::abs(e.plain_fluid_compression);
    r.worst_identity =
        std::max(r.worst_identity, std::abs(e.plain_fluid_pressure_power + e.plain_fluid_compression) / scale);
    r.worst_correction = std::max(r.worst_correction, std::abs(e.kernel_correction()) / std::abs(e.pressure_power));
    r.integral += dt * e.total();
    r.correction += dt * e.kernel_correction();
    r.walls += dt * e.walls();
    r.dissipation += dt * e.density_dissipation();
    r.peak_kinetic = std::max(r.peak_kinetic, simulation.energy().kinetic);
  }
  return r;
}

}  // namespace

TEST_CASE("Sloshing tank: energy budget with and without viscosity", "[energy][slow]") {
  // First sloshing mode: T = 2 pi / sqrt(g k tanh kd), k = pi / 1.0 m -> 1.23 s. Two periods.
  const double duration = 2.4, interval = 0.1;
  const KernelCorrection cspm = SphSettings{}.kernel_correction;  // the default: CSPM in momentum
  const auto rest = run_tank(sloshing_config(0.0, 0.0, cspm), duration, interval);
  const auto inviscid = run_tank(sloshing_config(0.2, 0.0, cspm), duration, interval);
  const auto viscous = run_tank(sloshing_config(0.2, 0.05, cspm), duration, interval);
  const auto rest_plain = run_tank(sloshing_config(0.0, 0.0, KernelCorrection::none), duration, interval);
  const auto inviscid_plain = run_tank(sloshing_config(0.2, 0.0, KernelCorrection::none), duration, interval);
  const double initial = inviscid.front().budget.mechanical_total() - rest.front().budget.mechanical_total();
  const double initial_plain =
      inviscid_plain.front().budget.mechanical_total() - rest_plain.front().budget.mechanical_total();
  std::printf("sloshing tank, d/dp = 20, U = 0.2 m/s: initial dynamic energy %.4f J/m\n", initial);
  std::printf("   t (s)   dynamic/initial: alpha=0 no correction   alpha=0 CSPM   alpha=0.05 CSPM   viscous dissipation/initial\n");
  double previous_dissipation = 0.0, highest_plain = 0.0, highest_cspm = 0.0;
  for (std::size_t k = 0; k < inviscid.size(); ++k) {
    const double base = rest[k].budget.mechanical_total();
    const double e0 = (inviscid[k].budget.mechanical_total() - base) / initial;
    const double e1 = (viscous[k].budget.mechanical_total() - base) / initial;
    const double plain =
        (inviscid_plain[k].budget.mechanical_total() - rest_plain[k].budget.mechanical_total()) / initial_plain;
    const double d1 = viscous[k].budget.viscous_dissipation / initial;
    if (k % 3 == 0) std::printf("   %5.2f   %10.4f   %10.4f   %10.4f   %10.4f\n", inviscid[k].time, plain, e0, e1, d1);
    highest_plain = std::max(highest_plain, plain);
    highest_cspm = std::max(highest_cspm, e0);
    // Viscosity only removes energy: its dissipation never decreases.
    REQUIRE(viscous[k].budget.viscous_dissipation >= previous_dissipation);
    previous_dissipation = viscous[k].budget.viscous_dissipation;
  }
  std::printf("highest dynamic/initial: %.4f without correction, %.4f with CSPM\n", highest_plain, highest_cspm);
  // Without the correction and without the Riemann limiter's pressure dissipation (eta = 0, the
  // default since stop 20) the scheme gains 0.49 % in the first quarter period (time integration
  // and the density filter; with eta = 1 it was 0.02 %) and then loses (0.965 after two periods);
  // 0.8 % allowed. With CSPM, whose corrected gradient is not antisymmetric between a pair, the
  // energy rises to 1.037 after two periods (1.016 with eta = 1, whose dissipation hid it); 5 %
  // allowed, so that a correction adding twice that fails.
  CHECK(highest_plain <= 1.008);
  CHECK(highest_cspm <= 1.05);
  const double final_inviscid = (inviscid.back().budget.mechanical_total() - rest.back().budget.mechanical_total()) / initial;
  const double final_viscous = (viscous.back().budget.mechanical_total() - rest.back().budget.mechanical_total()) / initial;
  const double dissipated = viscous.back().budget.viscous_dissipation / initial;
  std::printf("after two periods: alpha=0 keeps %.3f, alpha=0.05 keeps %.3f, recorded viscous dissipation %.3f\n",
              final_inviscid, final_viscous, dissipated);
  // The scheme's own dissipation and CSPM's gain at d/dp = 20: measured 1.037 after two periods
  // (0.979 with eta = 1); 0.95-1.05 allowed.
  CHECK(final_inviscid > 0.95);
  CHECK(final_inviscid <= 1.05);
  // Viscosity removed energy, and the budget accounts for it: the viscous run's deficit against the
  // inviscid run equals the recorded dissipation within 30 % of it.
  REQUIRE(dissipated > 0.02);
  CHECK(final_viscous < final_inviscid);
  CHECK(final_inviscid - final_viscous == Approx(dissipated).epsilon(0.3));
}

TEST_CASE("Energy exchange: the plain pair terms trade energy exactly and the budget closes", "[energy]") {
  // The section-2.2 closed tank (presets/validation-sloshing.toml) at dp = 0.02 m for one period:
  // without the density filter, with it (the default) and with delta-plus shifting as well. The
  // energy's change less the filter's and the shifting's jumps (EnergyBudget::rates_total) must
  // equal the time integral of the exchange's rates; at every step the fluid pairs' plain pressure
  // power and plain compression must cancel to rounding.
  struct Setting {
    int filter_interval;
    ParticleShifting shifting;
  };
  const int filter_default = SphSettings{}.density_filter_interval;
  for (const Setting setting : {Setting{0, ParticleShifting::none}, Setting{filter_default, ParticleShifting::none},
                                Setting{filter_default, ParticleShifting::delta_plus}}) {
    CaseConfig config = load_preset(preset_directory() + "/validation-sloshing.toml");
    config.sph.dp_m = 0.02;
    config.sph.density_filter_interval = setting.filter_interval;
    config.sph.shifting = setting.shifting;
    config.sph.shifting_coefficient = 2.0;
    FlumeCase flume(config);
    Simulation& simulation = flume.simulation();
    const EnergyBudget begin = simulation.energy();
    const double wave = begin.kinetic;
    const ExchangeIntegral r = integrate_exchange(simulation, 0.8);
    const EnergyBudget end = simulation.energy();
    const double change = end.mechanical_total() - begin.mechanical_total();
    const double rates_change = end.rates_total() - begin.rates_total();
    std::printf("closed tank, dp = 0.02 m, one period, density filter every %d steps, shifting %s, of the wave's "
                "energy %.4f J/m: change %+.4f = filter %+.4f + shifting %+.4f + the rest %+.4f; rates' integral "
                "%+.4f (CSPM %+.4f, walls %+.4f, U* dissipation %+.4f), off by %+.4f; plain pair identity %.1e\n",
                setting.filter_interval, setting.shifting == ParticleShifting::none ? "off" : "delta-plus A = 2", wave,
                change / wave, end.filter_change / wave, end.shifting_change / wave, rates_change / wave,
                r.integral / wave, r.correction / wave, r.walls / wave, r.dissipation / wave,
                (rates_change - r.integral) / wave, r.worst_identity);
    REQUIRE(r.worst_identity < 1e-10);
    REQUIRE(std::abs(change) > 0.01 * wave);  // there is something to account for at this resolution
    REQUIRE(std::abs(r.dissipation) < 0.2 * wave);
    // Each jump is counted where it is made: the filter only when it runs, shifting only when on.
    CHECK((end.filter_change != 0.0) == (setting.filter_interval > 0));
    CHECK((end.shifting_change != 0.0) == (setting.shifting != ParticleShifting::none));
    // The rates are taken at each step's end (a rectangle rule): 0.04 % of the wave's energy at
    // dp = 0.01 m over ten periods; 1 % allowed here.
    REQUIRE(std::abs(rates_change - r.integral) < 0.01 * wave);
    // energy.csv carries both jumps, so a user can close the same budget from a run's files.
    const std::map<std::string, double> row = energy_csv_row(flume);
    CHECK(row.at("density_filter_J_per_m") == Approx(end.filter_change).margin(1e-11 * wave));
    CHECK(row.at("shifting_J_per_m") == Approx(end.shifting_change).margin(1e-11 * wave));
    CHECK(row.at("total_J_per_m") == Approx(end.mechanical_total()).epsilon(1e-10));
  }
}

TEST_CASE("energy.csv: a resumed run keeps its file's columns, and an unknown column is refused", "[energy]") {
  const std::vector<std::string>& all = energy_column_names();
  REQUIRE(all.size() == 11);
  CHECK(all[9] == "density_filter_J_per_m");
  CHECK(all[10] == "shifting_J_per_m");
  // A run begun before the jumps were written (stop 41 and earlier) goes on with its nine columns.
  const std::string old_header =
      "time_s,kinetic_J_per_m,potential_J_per_m,internal_J_per_m,internal_eq10_J_per_m,viscous_dissipation_J_per_m,"
      "wall_work_J_per_m,total_J_per_m,water_area_m2,fluid_volume_m2";
  const std::vector<std::size_t> old_columns = energy_column_selection(old_header, "runs/x/energy.csv");
  REQUIRE(old_columns.size() == 9);
  for (std::size_t k = 0; k < old_columns.size(); ++k) CHECK(old_columns[k] == k);
  // The present header, with a CRLF line end, selects every column; an empty file too.
  std::string header = "time_s";
  for (const std::string& name : all) header += "," + name;
  CHECK(energy_column_selection(header + "\r", "e.csv").size() == all.size());
  CHECK(energy_column_selection("", "e.csv").size() == all.size());
  // A column this version does not write: the message names the file and the column.
  try {
    energy_column_selection("time_s,kinetic_J_per_m,enstrophy_per_m", "runs/x/energy.csv");
    FAIL("an unknown column was accepted");
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    CHECK(message.find("runs/x/energy.csv") != std::string::npos);
    CHECK(message.find("enstrophy_per_m") != std::string::npos);
  }
}

TEST_CASE("Energy exchange: with CSPM only in the reconstruction's gradient the pair forces add no energy",
          "[energy]") {
  // sph.kernel_correction = "cspm-gradient": plain gradients in both equations, so the pair forces'
  // power and the compression work cancel pair by pair and CSPM's gain (the default's largest source,
  // +1.7 of the 2.2 closed tank's 6.26 J/m over ten periods at dp = 0.01 m) is gone; CSPM stays in
  // the pressure gradient along which U*'s dissipation is reconstructed. With the density filter and
  // the shifting off (their jumps are not pair forces) the energy may then only fall, and by what U*'s
  // jump and the walls take.
  CaseConfig config = load_preset(preset_directory() + "/validation-sloshing.toml");
  config.sph.dp_m = 0.02;
  config.sph.density_filter_interval = 0;
  config.sph.shifting = ParticleShifting::none;
  config.sph.kernel_correction = KernelCorrection::gradient;
  config.sph.riemann_reconstruction = RiemannReconstruction::linear;
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  const double start = simulation.energy().mechanical_total(), wave = simulation.energy().kinetic;
  const ExchangeIntegral r = integrate_exchange(simulation, 0.8);
  const double integral = r.integral, correction = r.correction, walls = r.walls, dissipation = r.dissipation,
               worst_identity = r.worst_identity, worst_correction = r.worst_correction;
  const double change = simulation.energy().mechanical_total() - start;
  std::printf("closed tank, dp = 0.02 m, one period, cspm-gradient + linear U*, of the wave's energy %.4f J/m: change "
              "%+.4f, rates' integral %+.4f (CSPM %+.1e, walls %+.4f, U* dissipation %+.4f); largest CSPM share of "
              "the pressure power %.1e, plain pair identity %.1e\n",
              wave, change / wave, integral / wave, correction / wave, walls / wave, dissipation / wave,
              worst_correction, worst_identity);
  REQUIRE(worst_correction < 1e-10);  // sums of opposite terms: rounding only
  REQUIRE(worst_identity < 1e-9);  // (1.2e-10 measured: a step where both sums are small)
  REQUIRE(dissipation < 0.0);
  REQUIRE(change < 0.0);
  REQUIRE(std::abs(change - integral) < 0.01 * wave);
}

TEST_CASE("Forty periods in the closed tank: where the wave's energy goes period by period", "[energy][long]") {
  // validate --case sloshing-40 (dp = 0.01 m, 41 periods of 0.8 s) with the exchange's rates
  // integrated over each period, for the default and for the linear reconstruction of U*, each beside
  // the same tank at rest (its own drift, the baseline of E - E0). Stop 39: the default's loss does not
  // change after period 20; it is the steady balance of U*'s dissipation (-3 to -4 % of the wave's
  // energy each period) and CSPM's gain (+2.4 to +3.3 %). About 6 min per run on one core.
  struct Setting {
    const char* name;
    RiemannReconstruction reconstruction;
  };
  // One period, in units of the wave's starting energy.
  struct PeriodRow {
    double drift, peak_kinetic, change, rates, correction, walls, dissipation;
  };
  for (const Setting setting :
       {Setting{"stop 39's default", RiemannReconstruction::none}, Setting{"linear U*", RiemannReconstruction::linear}}) {
    std::vector<PeriodRow> rows[2];
    double wave = 0.0;
    for (const bool at_rest : {false, true}) {
      CaseConfig config = load_preset(preset_directory() + "/validation-sloshing.toml");
      config.sph.riemann_reconstruction = setting.reconstruction;
      // The method of stop 39, which this table describes: no shifting (its jumps are not rates), U*'s
      // weight 0.2.
      config.sph.shifting = ParticleShifting::none;
      config.sph.riemann_velocity_dissipation = 0.2;
      if (at_rest) config.water.sloshing_velocity_m_s = 0.0;
      FlumeCase flume(config);
      Simulation& simulation = flume.simulation();
      if (!at_rest) wave = simulation.energy().kinetic;
      const double start = simulation.energy().mechanical_total();
      double last = start;
      for (int period = 1; period <= 40; ++period) {
        const ExchangeIntegral r = integrate_exchange(simulation, 0.8 * period);
        const double now = simulation.energy().mechanical_total();
        rows[at_rest].push_back({(now - start) / wave, r.peak_kinetic / wave, (now - last) / wave, r.integral / wave,
                                 r.correction / wave, r.walls / wave, r.dissipation / wave});
        last = now;
      }
    }
    std::printf("closed tank, dp = 0.01 m, %s, of the wave's energy %.4f J/m (the tank at rest in brackets)\n"
                "period  E - E0           peak kinetic     per period: change  rates   CSPM     walls    U*       "
                "filter and rest\n",
                setting.name, wave);
    for (int k = 0; k < 40; ++k) {
      const PeriodRow& w = rows[0][k];
      const PeriodRow& rest = rows[1][k];
      // The density filter's jumps and the time integration: what the rates do not account for.
      const double unaccounted = w.change - w.rates;
      if (k < 3 || k % 5 == 4)
        std::printf("%4d  %+8.4f (%+7.4f)  %7.4f (%6.4f)   %+8.4f %+8.4f %+8.4f %+8.4f %+8.4f %+8.4f\n", k + 1, w.drift,
                    rest.drift, w.peak_kinetic, rest.peak_kinetic, w.change, w.rates, w.correction, w.walls,
                    w.dissipation, unaccounted);
      // 0.2-0.6 % of the wave's energy per period measured; 1 % allowed.
      CHECK(std::abs(unaccounted) < 0.01);
      CHECK(w.dissipation < 0.0);  // U*'s jump only dissipates
    }
  }
}
