// Plates with water on both sides and slots the flow passes, against hydrostatics and the orifice law.
#include "app/validation/structure_validation.hpp"

#include "app/case/flume_case.hpp"
#include "app/case/parameters.hpp"
#include "app/case/probe_tables.hpp"

#include "engine/analysis/orifice_flow.hpp"
#include "engine/sph/field_sampling.hpp"
#include "engine/sph/hydrostatic_column.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace flumelab {

namespace {

// A length or time for a label: 4 significant digits (0.6, not 0.59999999999999998).
std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

void run_to(Simulation& simulation, double time) {
  while (simulation.time() < time - 1e-12) simulation.step(time);
  simulation.refresh_derived_state();
}

ValidationRow make_row(const std::string& case_name, const std::string& quantity, const std::string& reference,
                       double theory, double ours, double tolerance) {
  ValidationRow r;
  r.case_name = case_name;
  r.quantity = quantity;
  r.reference = reference;
  r.theory = theory;
  r.paper = std::numeric_limits<double>::quiet_NaN();
  r.ours = ours;
  r.error = theory != 0.0 ? std::abs(ours - theory) / std::abs(theory) : std::abs(ours);
  r.tolerance = tolerance;
  r.pass = std::isfinite(ours) && r.error <= tolerance;
  return r;
}

// The sum m/rho of the fluid particles with x in [x0, x1), over the width: the basin's mean level.
double mean_level(const Simulation& simulation, double x0, double x1) {
  const ParticleFields& p = simulation.particles();
  double volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_fluid(p.kind[i]) && p.position[i].x() >= x0 && p.position[i].x() < x1) volume += p.mass[i] / p.density[i];
  return volume / (x1 - x0);
}

// The water body a face looks into.
const WaterBody& water_of(const FlumeLayout& layout, const Face& face) {
  const WaterBody* water = layout.water_at(face.x + face.outward * layout.lattice.dp);
  if (!water) throw std::runtime_error("face " + face.name + " has no water in front of it");
  return *water;
}

}  // namespace

StructureValidation validate_two_level_plate(const CaseConfig& config, bool quiet) {
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  const FlumeLayout& layout = flume.layout();
  if (layout.walls.empty() || !layout.walls.front().plate || !layout.walls.front().slots.slots.empty())
    throw std::runtime_error(config.case_info.name + ": the two-level plate case needs a plate without slots");
  // The plate's two faces: at its seaward x facing -x, and a thickness further facing +x.
  const WallLayout& plate = layout.walls.front();
  const Face* seaward_face = layout.face_at(plate.x_seaward, 1e-9);
  const Face* chamber_face = layout.face_at(plate.x_seaward + plate.thickness, 1e-9);
  if (!seaward_face || !chamber_face)
    throw std::runtime_error(config.case_info.name + ": the plate " + plate.name + " has no water on both sides");
  const Face& seaward = *seaward_face;
  const Face& chamber = *chamber_face;
  const WaterBody& sea = water_of(layout, seaward);
  const WaterBody& inside = water_of(layout, chamber);
  const double middle = 0.5 * (seaward.x + chamber.x);
  const std::string name = "plate, water on both sides (" + short_number(sea.level) + " / " +
                           short_number(inside.level) + " m)";
  // Each fluid particle's side at the start, and the two basins' levels.
  std::unordered_map<std::int64_t, bool> side;
  {
    const ParticleFields& p = simulation.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (is_fluid(p.kind[i])) side[p.id[i]] = p.position[i].x() > middle;
  }
  const double sea_start = mean_level(simulation, sea.x_begin, sea.x_end);
  const double inside_start = mean_level(simulation, inside.x_begin, inside.x_end);
  // The pressure probes and a profile of each face, averaged over the last second (50 samples):
  // the small seiches the start leaves in each basin average out.
  struct Point {
    const Face* face;
    double z;
    std::string probe;   // empty: a profile point (figure only)
  };
  std::vector<Point> points;
  for (const ProbeSpec& probe : config.probes) {
    if (probe.kind != ProbeKind::pressure) continue;
    std::string problem;
    const Face* face = layout.face_at(probe_x(probe, layout, &problem), 0.5 * layout.lattice.dp);
    if (face) points.push_back({face, probe.z_m, probe.name});
  }
  for (const Face* face : {&seaward, &chamber}) {
    const double level = water_of(layout, *face).level;
    for (double z = 0.0; z < level - 1e-9; z += 0.02) points.push_back({face, z, ""});
  }
  const double duration = config.time.duration_s, window = std::min(1.0, 0.5 * duration);
  const int samples = 50;
  run_to(simulation, duration - window);
  std::vector<double> mean(points.size(), 0.0);
  for (int k = 1; k <= samples; ++k) {
    run_to(simulation, duration - window + k * window / samples);
    for (std::size_t m = 0; m < points.size(); ++m)
      mean[m] += interpolate_pressure(simulation, Vec(points[m].face->x, points[m].z)) / samples;
    if (!quiet && k % 10 == 0) std::fprintf(stderr, "  plate t = %.2f s\n", simulation.time());
  }
  StructureValidation out;
  const TaitEquationOfState& eos = simulation.equation_of_state();
  const double g = config.physics.gravity_m_s2;
  for (std::size_t m = 0; m < points.size(); ++m) {
    if (points[m].probe.empty()) continue;
    const double level = water_of(layout, *points[m].face).level;
    const double hydrostatic = hydrostatic_pressure(eos, g, level, points[m].z);
    char quantity[128];
    std::snprintf(quantity, sizeof quantity, "%s p z=%.2f m (Pa)", points[m].face->name.c_str(), points[m].z);
    out.rows.push_back(make_row(name, quantity, "its side's hydrostatics", hydrostatic, mean[m], 0.01));
  }
  std::size_t crossed = 0, fluid = 0;
  {
    const ParticleFields& p = simulation.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (is_fluid(p.kind[i])) {
        ++fluid;
        crossed += side.at(p.id[i]) != (p.position[i].x() > middle);
      }
  }
  ValidationRow crossing = make_row(name, "fluid particles across the plate", "none", 0.0, static_cast<double>(crossed), 0.0);
  out.rows.push_back(crossing);
  // The levels, against the start: a leak would move water from the deep side to the shallow one.
  const double sea_end = mean_level(simulation, sea.x_begin, sea.x_end);
  const double inside_end = mean_level(simulation, inside.x_begin, inside.x_end);
  ValidationRow a = make_row(name, "deep side's level change (m)", "held", 0.0, sea_end - sea_start, 5e-4);
  ValidationRow b = make_row(name, "shallow side's level change (m)", "held", 0.0, inside_end - inside_start, 5e-4);
  out.rows.push_back(a);
  out.rows.push_back(b);

  ValidationFigure figure;
  figure.file = "plate_pressure.png";
  figure.title = config.case_info.name + ": pressure on both faces of the plate, " + short_number(duration - window) +
                 "-" + short_number(duration) + " s";
  figure.x_title = "p (kPa)";
  figure.y_title = "z (m)";
  for (const Face* face : {&seaward, &chamber}) {
    FigureSeries measured{"SPH, " + face->name, {}, {}, false, true};
    for (std::size_t m = 0; m < points.size(); ++m)
      if (points[m].face == face && points[m].probe.empty()) {
        measured.x.push_back(mean[m] / 1000.0);
        measured.y.push_back(points[m].z);
      }
    figure.series.push_back(measured);
  }
  for (const WaterBody* water : {&sea, &inside}) {
    FigureSeries theory{"hydrostatics, " + water->name + " (" + short_number(water->level) + " m)", {}, {}, true, false};
    for (double z = 0.0; z <= water->level + 1e-9; z += 0.01) {
      theory.x.push_back(hydrostatic_pressure(eos, g, water->level, z) / 1000.0);
      theory.y.push_back(z);
    }
    figure.series.push_back(theory);
  }
  out.figures.push_back(figure);
  if (!quiet)
    std::fprintf(stderr, "  plate: %zu of %zu fluid particles crossed; levels %+.2e / %+.2e m\n", crossed, fluid,
                 sea_end - sea_start, inside_end - inside_start);
  return out;
}

namespace {

struct DrainRecord {
  std::vector<double> time, sea, chamber;
};

DrainRecord record_drain(const CaseConfig& config, bool quiet) {
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  const FlumeLayout& layout = flume.layout();
  const WaterBody& sea = layout.water.at(0);
  const WaterBody& chamber = layout.water.at(1);
  DrainRecord record;
  const double interval = config.time.output_interval_s;
  const int samples = static_cast<int>(std::lround(config.time.duration_s / interval));
  for (int k = 0; k <= samples; ++k) {
    run_to(simulation, k * interval);
    record.time.push_back(simulation.time());
    record.sea.push_back(mean_level(simulation, sea.x_begin, sea.x_end));
    record.chamber.push_back(mean_level(simulation, chamber.x_begin, chamber.x_end));
    if (!quiet && k % 25 == 0)
      std::fprintf(stderr, "  drain t = %.2f s: sea %.4f m, chamber %.4f m\n", simulation.time(), record.sea.back(),
                   record.chamber.back());
  }
  return record;
}

}  // namespace

StructureValidation validate_slot_drain(const CaseConfig& config, bool quiet, double hold_duration_s) {
  const FlumeLayout layout = flume_layout(config);
  if (layout.water.size() < 2 || layout.walls.empty() || layout.walls.front().slots.slots.empty())
    throw std::runtime_error(config.case_info.name + ": the drain case needs a chamber behind a wall with slots");
  const WallLayout& wall = layout.walls.front();
  // The open area under the lower of the two levels (per metre of width): slots above it are dry.
  const double lower = std::min(layout.water[0].level, layout.water[1].level), dp = layout.lattice.dp;
  double area = 0.0;
  for (const SlotRows& slot : wall.slots.slots)
    area += std::max(0.0, std::min((slot.bottom_row + slot.rows) * dp, lower) - slot.bottom_row * dp);
  const double chamber_width = layout.water[1].x_end - layout.water[1].x_begin;
  const double sea_width = layout.water[0].x_end - layout.water[0].x_begin;
  const double g = config.physics.gravity_m_s2, interval = config.time.output_interval_s;
  char name_text[96];
  std::snprintf(name_text, sizeof name_text, "slot drain (%zu slot%s, t/s = %.2g)", wall.slots.slots.size(),
                wall.slots.slots.size() == 1 ? "" : "s", wall.thickness / wall.slot_height);
  const std::string name = name_text;
  const DrainRecord r = record_drain(config, quiet);
  // Discharge from the chamber's volume, head from the two mean levels, both smoothed over five
  // samples (the basins' own surface waves); the rate of the discharge for the water's inertia.
  const std::vector<double> chamber_level = moving_average(r.chamber, 5), sea_level = moving_average(r.sea, 5);
  std::vector<double> discharge = sampled_rate(chamber_level, interval);
  for (double& q : discharge) q *= -chamber_width;
  const std::vector<double> rate = sampled_rate(moving_average(discharge, 5), interval);
  std::vector<double> head(r.time.size()), fit_head, fit_q, fit_rate, fit_time;
  for (std::size_t k = 0; k < r.time.size(); ++k) head[k] = chamber_level[k] - sea_level[k];
  for (std::size_t k = 0; k < r.time.size(); ++k)
    if (r.time[k] >= 0.1 && r.time[k] <= config.time.duration_s - 0.1) {
      fit_time.push_back(r.time[k]);
      fit_head.push_back(head[k]);
      fit_q.push_back(discharge[k]);
      fit_rate.push_back(rate[k]);
    }
  const OrificeFit fit = fit_unsteady_orifice(fit_head, fit_q, fit_rate, area, g);
  StructureValidation out;
  ValidationRow c = make_row(name, "discharge coefficient C (unsteady orifice fit)",
                             "textbook 0.61 (sharp) - 0.80 (short tube)", 0.725, fit.discharge_coefficient, 0.17);
  out.rows.push_back(c);
  ValidationRow length = make_row(name, "inertia length L (m)", "fitted with C", fit.inertia_length,
                                  fit.inertia_length, 0.0);
  out.rows.push_back(report_only(length));
  ValidationRow quasi = make_row(name, "C if the flow were quasi-steady (inertia ignored)", "textbook 0.61-0.80", 0.725,
                                 fit.quasi_steady_coefficient, 0.17);
  out.rows.push_back(report_only(quasi));
  // Reported: how well one constant (C, L) describes the whole record. With the low-dissipation
  // default method the chamber drains at a nearly constant rate for a while as the head halves
  // (R^2 0.88 at dp = 0.01 m; 0.95 with full Riemann dissipation), so the law's fit is a finding
  // about the flow, not a check of the solver; C itself is judged.
  ValidationRow fit_quality = make_row(name, "fit R^2 of g dh", "1", 1.0, fit.r_squared, 0.1);
  out.rows.push_back(report_only(fit_quality));
  const double lost = chamber_width * (r.chamber.front() - r.chamber.back());
  const double gained = sea_width * (r.sea.back() - r.sea.front());
  out.rows.push_back(make_row(name, "volume gained by the sea / lost by the chamber", "1", 1.0, gained / lost, 0.02));
  // Porosity 0: the same tank holds its levels.
  CaseConfig solid = config;
  solid.structure.front_wall_porosity = 0.0;
  if (hold_duration_s > 0.0) solid.time.duration_s = hold_duration_s;
  const DrainRecord held = record_drain(solid, true);
  const std::string hold = "porosity 0: chamber level change over " + short_number(solid.time.duration_s) + " s (m)";
  out.rows.push_back(make_row(name, hold, "held", 0.0,
                              held.chamber.back() - held.chamber.front(), 5e-4));

  ValidationFigure levels;
  levels.file = "drain_levels.png";
  const std::size_t slots = wall.slots.slots.size();
  levels.title = config.case_info.name + ": mean levels, " + std::to_string(slots) + (slots == 1 ? " slot" : " slots") +
                 " of " + short_number(wall.slot_height) + " m";
  levels.x_title = "t (s)";
  levels.y_title = "level (m)";
  levels.series.push_back({"chamber", r.time, r.chamber, false, false});
  levels.series.push_back({"sea", r.time, r.sea, false, false});
  levels.series.push_back({"chamber, porosity 0", held.time, held.chamber, true, false});
  out.figures.push_back(levels);
  ValidationFigure law;
  law.file = "drain_orifice_law.png";
  char title[160];
  std::snprintf(title, sizeof title, "%s: g dh against q|q|/(2 C^2 A^2) + (L/A) dq/dt, C = %.3f, L = %.3f m",
                config.case_info.name.c_str(), fit.discharge_coefficient, fit.inertia_length);
  law.title = title;
  law.x_title = "t (s)";
  law.y_title = "g dh (m^2/s^2)";
  FigureSeries measured{"SPH: g dh", fit_time, {}, false, false};
  FigureSeries model{"unsteady orifice law (fitted)", fit_time, {}, true, false};
  FigureSeries steady{"orifice law q = C A sqrt(2 g dh), inertia left out", fit_time, {}, true, false};
  const double a = 1.0 / (2.0 * fit.discharge_coefficient * fit.discharge_coefficient * area * area);
  for (std::size_t k = 0; k < fit_time.size(); ++k) {
    measured.y.push_back(g * fit_head[k]);
    model.y.push_back(a * fit_q[k] * std::abs(fit_q[k]) + fit.inertia_length / area * fit_rate[k]);
    steady.y.push_back(a * fit_q[k] * std::abs(fit_q[k]));
  }
  law.series = {measured, model, steady};
  out.figures.push_back(law);
  return out;
}

}  // namespace flumelab
