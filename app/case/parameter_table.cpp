// The parameter table of flumelab presets and of their [[probe]] tables: each key declared once.
#include "app/case/parameters.hpp"

#include "render/colormap_names.hpp"

namespace flumelab {

namespace {

// render's colour maps, by the one list of their names (a header without VTK).
std::vector<std::pair<std::string, std::string>> colormap_choices() {
  std::vector<std::pair<std::string, std::string>> choices;
  for (const char* name : colormap_names) choices.emplace_back(name, name);
  return choices;
}

template <class T>
Parameter<T> number(std::string key, std::string label, std::string unit, Real lo, Real hi, std::string description,
                    std::function<Real&(T&)> field) {
  Parameter<T> p;
  p.key = std::move(key);
  p.label = std::move(label);
  p.unit = std::move(unit);
  p.type = ParameterType::number;
  p.minimum = lo;
  p.maximum = hi;
  p.description = std::move(description);
  p.number = std::move(field);
  return p;
}

// A number that may be left unset: `automatic` says what it is then.
template <class T>
Parameter<T> optional_number(std::string key, std::string label, std::string unit, Real lo, Real hi,
                             std::string automatic, std::string description, std::function<Real&(T&)> field) {
  Parameter<T> p = number<T>(std::move(key), std::move(label), std::move(unit), lo, hi, std::move(description),
                             std::move(field));
  p.automatic = std::move(automatic);
  return p;
}

template <class T>
Parameter<T> integer(std::string key, std::string label, Real lo, Real hi, std::string description,
                     std::function<int&(T&)> field) {
  Parameter<T> p;
  p.key = std::move(key);
  p.label = std::move(label);
  p.type = ParameterType::integer;
  p.minimum = lo;
  p.maximum = hi;
  p.description = std::move(description);
  p.integer = std::move(field);
  return p;
}

template <class T>
Parameter<T> text(std::string key, std::string label, std::string description, std::function<std::string&(T&)> field) {
  Parameter<T> p;
  p.key = std::move(key);
  p.label = std::move(label);
  p.type = ParameterType::text;
  p.description = std::move(description);
  p.text = std::move(field);
  return p;
}

// A string enum: the names written in files and the values they stand for.
template <class T, class E>
Parameter<T> choice(std::string key, std::string label, std::vector<std::pair<std::string, E>> options,
                    std::string description, std::function<E&(T&)> field) {
  Parameter<T> p;
  p.key = std::move(key);
  p.label = std::move(label);
  p.type = ParameterType::choice;
  p.description = std::move(description);
  for (const auto& option : options) p.choices.push_back(option.first);
  p.choice_index = [options, field](const T& target) {
    const E value = field(const_cast<T&>(target));
    for (std::size_t k = 0; k < options.size(); ++k)
      if (options[k].second == value) return static_cast<int>(k);
    return -1;
  };
  p.set_choice_index = [options, field](T& target, int k) { field(target) = options[k].second; };
  return p;
}

template <class T>
Parameter<T> number_list(std::string key, std::string label, std::string unit, Real lo, Real hi,
                         std::string description, std::function<std::vector<Real>&(T&)> field) {
  Parameter<T> p = number<T>(std::move(key), std::move(label), std::move(unit), lo, hi, std::move(description), {});
  p.type = ParameterType::number_list;
  p.numbers = std::move(field);
  return p;
}

const std::vector<std::pair<std::string, bool>> on_off = {{"on", true}, {"off", false}};

std::vector<ParameterSpec> make_table() {
  using C = CaseConfig;
  return {
      text<C>("case.name", "Case name", "short name of the case, used in titles",
              [](C& c) -> std::string& { return c.case_info.name; }),
      text<C>("case.description", "Description", "free text describing the case",
              [](C& c) -> std::string& { return c.case_info.description; }),
      number<C>("case.max_memory_gb", "Memory limit", "GB", 0.01, 100000.0,
                "a case whose particles are estimated to need more memory than this (about 600 bytes a "
                "particle: fields, neighbour lists, outputs) is refused before it is built; raise it on a "
                "bigger machine",
                [](C& c) -> Real& { return c.case_info.max_memory_gb; }),

      number<C>("tank.length_m", "Tank length", "m", 0.05, 100.0, "inner length of the tank or flume (x from 0)",
                [](C& c) -> Real& { return c.tank.length_m; }),
      number<C>("tank.height_m", "Wall height", "m", 0.05, 20.0, "height of the side walls above the bed",
                [](C& c) -> Real& { return c.tank.height_m; }),

      number<C>("water.depth_m", "Water depth", "m", 0.01, 20.0,
                "still-water depth of the open flume (height of the water column); the chambers' too unless "
                "structure.chamber_fill_m is set",
                [](C& c) -> Real& { return c.water.depth_m; }),
      number<C>("water.column_width_m", "Water column width", "m", 0.0, 100.0,
                "width of the water column against the left wall; 0 fills the whole tank (dam break: a)",
                [](C& c) -> Real& { return c.water.column_width_m; }),
      number<C>("water.sloshing_velocity_m_s", "Sloshing velocity", "m/s", 0.0, 10.0,
                "amplitude of an initial sloshing velocity field of water.sloshing_mode (0 = water at rest)",
                [](C& c) -> Real& { return c.water.sloshing_velocity_m_s; }),
      number<C>("water.sloshing_mode", "Sloshing mode", "", 1.0, 8.0,
                "which sloshing mode the initial velocity field has: k = mode pi / tank length (a whole number)",
                [](C& c) -> Real& { return c.water.sloshing_mode; }),
      choice<C, SloshingStartPressure>(
          "water.sloshing_start_pressure", "Sloshing start pressure",
          {{"flow", SloshingStartPressure::flow}, {"hydrostatic", SloshingStartPressure::hydrostatic}},
          "flow: a sloshing start begins with its incompressible flow's pressure (the still water's plus the "
          "velocity field's, 190 Pa at the bed of the 2.2 tank), as the potential-flow reference does; "
          "hydrostatic: with the still water's alone, which the water then corrects by a sound wave",
          [](C& c) -> SloshingStartPressure& { return c.water.sloshing_start_pressure; }),

      number<C>("physics.gravity_m_s2", "Gravity", "m/s^2", 0.1, 100.0,
                "gravitational acceleration (downwards); a flume needs it: the sound speed, the hydrostatic start "
                "and every wave scale with it",
                [](C& c) -> Real& { return c.physics.gravity_m_s2; }),
      number<C>("physics.rest_density_kg_m3", "Rest density", "kg/m^3", 1.0, 20000.0, "reference density rho0",
                [](C& c) -> Real& { return c.physics.rest_density_kg_m3; }),

      choice<C, Scheme>("sph.scheme", "Scheme", {{"riemann", Scheme::riemann}, {"delta-sph", Scheme::delta_sph}},
                        "riemann: the paper's Riemann-solver SPH with CSPM and density filter; delta-sph: classic "
                        "WCSPH with Molteni-Colagrossi density diffusion",
                        [](C& c) -> Scheme& { return c.sph.scheme; }),
      choice<C, KernelType>("sph.kernel", "Kernel",
                            {{"wendland", KernelType::wendland},
                             {"wendland-c4", KernelType::wendland_c4},
                             {"cubic-spline", KernelType::cubic_spline}},
                            "smoothing kernel (support 2h)", [](C& c) -> KernelType& { return c.sph.kernel; }),
      number<C>("sph.dp_m", "Particle spacing", "m", 1e-4, 1.0, "initial inter-particle distance dp",
                [](C& c) -> Real& { return c.sph.dp_m; }),
      number<C>("sph.coefh", "Smoothing ratio h/dp", "", 1.0, 2.5, "smoothing length h = coefh * dp",
                [](C& c) -> Real& { return c.sph.coefh; }),
      number<C>("sph.coefsound", "Sound-speed factor", "", 5.0, 100.0,
                "artificial sound speed c0 = coefsound * sqrt(g d), d the deepest water at the start (water.depth_m, "
                "or structure.chamber_fill_m where higher)",
                [](C& c) -> Real& { return c.sph.coefsound; }),
      number<C>("sph.cfl", "Courant number", "", 0.01, 0.5,
                "dt = cfl * h / (c0 + max |v|), with force and viscous limits (0.4: 0.8 dp/c at h = 2 dp)",
                [](C& c) -> Real& { return c.sph.cfl; }),
      choice<C, RiemannLimiter>("sph.riemann_limiter", "Riemann limiter",
                                {{"low-dissipation", RiemannLimiter::low_dissipation}, {"none", RiemannLimiter::none}},
                                "low-dissipation: limiter of Zhang, Hu & Adams 2017 (eta); none: full acoustic "
                                "dissipation",
                                [](C& c) -> RiemannLimiter& { return c.sph.riemann_limiter; }),
      number<C>("sph.riemann_limiter_eta", "Limiter eta", "", 0.0, 10.0, "eta of the low-dissipation limiter",
                [](C& c) -> Real& { return c.sph.riemann_limiter_eta; }),
      number<C>("sph.riemann_velocity_dissipation", "Riemann U* dissipation", "", 0.0, 1.0,
                "weight of the pressure jump in the interface velocity U* (1 = full acoustic solution; it acts as "
                "a density diffusion of about weight * c0 * h)",
                [](C& c) -> Real& { return c.sph.riemann_velocity_dissipation; }),
      choice<C, RiemannReconstruction>(
          "sph.riemann_reconstruction", "Riemann reconstruction",
          {{"none", RiemannReconstruction::none}, {"linear", RiemannReconstruction::linear}},
          "what U*'s dissipation leaves alone. linear: each side's pressure carried to the pair's mid point along "
          "its CSPM pressure gradient (MUSCL-type), so no linear pressure field is diffused: neither still water's "
          "nor a wave's, whose vertical gradient at a crest or trough differs from rho g by the fluid's acceleration; "
          "none: the particles' own pressures, less the hydrostatic jump with sph.hydrostatic_correction",
          [](C& c) -> RiemannReconstruction& { return c.sph.riemann_reconstruction; }),
      choice<C, KernelCorrection>(
          "sph.kernel_correction", "Kernel correction",
          {{"cspm-momentum", KernelCorrection::momentum},
           {"cspm", KernelCorrection::both},
           {"cspm-gradient", KernelCorrection::gradient},
           {"none", KernelCorrection::none}},
          "CSPM-corrected kernel gradient (Chen & Beraun 1999) where well conditioned. cspm-momentum: in the "
          "momentum equation, with the plain gradient in the continuity equation so that the density follows the "
          "particles' spacing; cspm: in both (the corrected continuity does not see a compacting arrangement: in a "
          "30 s standing-wave run the fluid packed 3.4 % closer and the water level fell 9-18 mm); cspm-gradient: "
          "plain gradients in both equations (their pair forces and compression work cancel exactly) and CSPM only "
          "in the pressure gradient of sph.riemann_reconstruction = linear; none: plain gradients",
          [](C& c) -> KernelCorrection& { return c.sph.kernel_correction; }),
      integer<C>("sph.density_filter_interval", "Density filter interval", 0, 100000,
                 "steps between Colagrossi-Landrini (Shepard) density filters; 0 = off",
                 [](C& c) -> int& { return c.sph.density_filter_interval; }),
      number<C>("sph.artificial_viscosity_alpha", "Viscosity alpha", "", 0.0, 1.0,
                "Monaghan artificial viscosity alpha (paper eq. 8); 0 = off",
                [](C& c) -> Real& { return c.sph.artificial_viscosity_alpha; }),
      number<C>("sph.artificial_viscosity_beta", "Viscosity beta", "", 0.0, 2.0, "Monaghan artificial viscosity beta",
                [](C& c) -> Real& { return c.sph.artificial_viscosity_beta; }),
      number<C>("sph.delta_sph_coefficient", "Density diffusion delta", "", 0.0, 1.0,
                "Molteni-Colagrossi density diffusion coefficient (delta-sph scheme only)",
                [](C& c) -> Real& { return c.sph.delta_sph_coefficient; }),
      choice<C, bool>("sph.hydrostatic_correction", "Hydrostatic correction", on_off,
                      "on: the Riemann dissipation and the delta-SPH diffusion act on the departure from hydrostatic "
                      "pressure/density (Fourtakas et al. 2019), so still water stays at rest; off: the original terms",
                      [](C& c) -> bool& { return c.sph.hydrostatic_correction; }),
      choice<C, WallCondition>("sph.wall_condition", "Wall condition",
                               {{"free-slip", WallCondition::free_slip}, {"no-slip", WallCondition::no_slip}},
                               "velocity condition of boundary particles (Adami, Hu & Adams 2012)",
                               [](C& c) -> WallCondition& { return c.sph.wall_condition; }),
      choice<C, ParticleShifting>(
          "sph.shifting", "Particle shifting", {{"none", ParticleShifting::none}, {"delta-plus", ParticleShifting::delta_plus}},
          "delta-plus: particle shifting of Sun et al. (2017) after each step, with the tensile term, only along the "
          "free surface on it and next to it (moment-matrix eigenvalue; Lind et al. 2012), none in a splash; "
          "densities follow the particles' spacing (the summation density's change under the shifts), velocities "
          "a Taylor step to the new positions; none: particles move with the flow only",
          [](C& c) -> ParticleShifting& { return c.sph.shifting; }),
      number<C>("sph.shifting_coefficient", "Shifting coefficient", "", 0.0, 20.0,
                "A in dr = -A h U dt sum_j [1 + 0.2 (W_ij/W(dp))^4] V_j grad W_ij (U the largest fluid speed); "
                "each shift at most 0.05 dp",
                [](C& c) -> Real& { return c.sph.shifting_coefficient; }),
      integer<C>("sph.shifting_interval", "Shifting interval", 1, 1000,
                 "steps between shifts; a shift stands for that many steps' time",
                 [](C& c) -> int& { return c.sph.shifting_interval; }),
      number<C>("sph.shifting_wall_gap", "Shifting wall gap", "dp", 0.0, 4.0,
                "fluid particles closer than this many spacings to a boundary particle (walls, paddle, structures) "
                "are not shifted; boundary particles beyond the kernel's support 2h are not seen; 0: every fluid "
                "particle shifts",
                [](C& c) -> Real& { return c.sph.shifting_wall_gap; }),
      integer<C>("sph.boundary_layers", "Boundary layers", 0, 10,
                 "layers of boundary particles; 0 = enough to fill the kernel support",
                 [](C& c) -> int& { return c.sph.boundary_layers; }),

      choice<C, WavemakerType>("wavemaker.type", "Wavemaker",
                               {{"none", WavemakerType::none}, {"piston", WavemakerType::piston}},
                               "none: a fixed left wall; piston: a piston paddle at x = 0",
                               [](C& c) -> WavemakerType& { return c.wavemaker.type; }),
      number<C>("wavemaker.period_s", "Wave period T", "s", 0.2, 20.0, "period of the regular waves",
                [](C& c) -> Real& { return c.wavemaker.period_s; }),
      number<C>("wavemaker.height_m", "Wave height H", "m", 0.001, 5.0, "target incident wave height (crest to trough)",
                [](C& c) -> Real& { return c.wavemaker.height_m; }),
      choice<C, PaddleTheory>("wavemaker.order", "Paddle theory",
                              {{"first", PaddleTheory::first}, {"second", PaddleTheory::second}},
                              "first: Biesel transfer function; second: adds Madsen's (1971) second-harmonic paddle "
                              "motion",
                              [](C& c) -> PaddleTheory& { return c.wavemaker.order; }),
      number<C>("wavemaker.ramp_periods", "Start ramp", "periods", 0.0, 50.0, "smooth start of the paddle motion",
                [](C& c) -> Real& { return c.wavemaker.ramp_periods; }),
      number<C>("wavemaker.generation_periods", "Wave train length", "periods", 0.0, 100000.0,
                "0: waves for the whole run; > 0: the paddle stops making waves after this many periods, ramped down "
                "like the start (a wave train, e.g. to test the absorption alone)",
                [](C& c) -> Real& { return c.wavemaker.generation_periods; }),
      choice<C, bool>("wavemaker.absorption", "Active absorption", on_off,
                      "on: the paddle absorbs waves coming back from the structure (AWAS-style velocity correction)",
                      [](C& c) -> bool& { return c.wavemaker.absorption; }),
      number<C>("wavemaker.absorption_gauge_offset_m", "Absorption gauge offset", "m", 0.0, 0.06,
                "distance in front of the paddle of the gauge that drives the absorption (its reading is moved to the "
                "paddle by the design wave's travel time; the absorption loop's delay grows with it, and past 0.06 m "
                "it re-reflects more and more; default 0.05 m)",
                [](C& c) -> Real& { return c.wavemaker.absorption_gauge_offset_m; }),
      choice<C, bool>("wavemaker.absorption_near_field", "Near-field correction", on_off,
                      "on: the paddle's own evanescent near field (linear theory at the gauge's offset) is taken out of "
                      "the absorption gauge's reading before it is compared with the target wave",
                      [](C& c) -> bool& { return c.wavemaker.absorption_near_field; }),
      choice<C, AbsorptionFilter>(
          "wavemaker.absorption_filter", "Absorption filter",
          {{"first-harmonic", AbsorptionFilter::first_harmonic}, {"broadband", AbsorptionFilter::broadband}},
          "first-harmonic: only the reflected-wave estimate's design-frequency part over the last period drives the "
          "paddle (regular waves; the standing wave's bound harmonics and set-up at the gauge make no paddle motion); "
          "broadband: all of it less its two-period mean",
          [](C& c) -> AbsorptionFilter& { return c.wavemaker.absorption_filter; }),
      choice<C, AbsorberCalibration>(
          "wavemaker.absorption_calibration", "Absorber calibration",
          {{"off", AbsorberCalibration::off}, {"on", AbsorberCalibration::on}, {"auto", AbsorberCalibration::automatic}},
          "on: from a period after the start ramp until two periods before the structure's reflection can return, "
          "the absorber is held off and the paddle's real transfer at the design frequency (its gauge's reading "
          "against the target wave, amplitude and phase) is measured; afterwards the absorber uses it "
          "(first-harmonic filter only). auto: on where that window holds a whole period, else off",
          [](C& c) -> AbsorberCalibration& { return c.wavemaker.absorption_calibration; }),
      number<C>("wavemaker.drift_correction_periods", "Drift correction", "periods", 0.5, 100.0,
                "time constant pulling the absorbing paddle back to its mean position",
                [](C& c) -> Real& { return c.wavemaker.drift_correction_periods; }),

      choice<C, StructureType>(
          "structure.type", "Structure",
          {{"none", StructureType::none},
           {"solid-caisson", StructureType::solid_caisson},
           {"perforated-caisson", StructureType::perforated_caisson},
           {"double-perforated-caisson", StructureType::double_perforated_caisson}},
          "structure standing on the bed at the right end: a solid caisson; a perforated caisson (perforated front "
          "wall, one wave chamber, solid back wall); a double-chamber perforated caisson (perforated front and middle "
          "walls, two chambers, solid back wall, no roof; Tang et al. 2024 section 3)",
          [](C& c) -> StructureType& { return c.structure.type; }),
      number<C>("structure.width_m", "Caisson width", "m", 0.01, 50.0,
                "caisson section width (paper: 0.65 m); its seaward face is at tank.length_m - structure.width_m",
                [](C& c) -> Real& { return c.structure.width_m; }),
      number<C>("structure.height_m", "Caisson height", "m", 0.01, 20.0, "caisson height above the bed (paper: 1 m)",
                [](C& c) -> Real& { return c.structure.height_m; }),
      number<C>("structure.chamber_width_m", "Chamber width B", "m", 0.0, 50.0,
                "total width B of the wave chambers of a perforated caisson (between the walls)",
                [](C& c) -> Real& { return c.structure.chamber_width_m; }),
      optional_number<C>("structure.front_chamber_width_m", "Front chamber B1", "m", 0.0, 50.0, "B / 2, or B - B2",
                         "width B1 of the front (seaward) chamber of a double-chamber caisson",
                         [](C& c) -> Real& { return c.structure.front_chamber_width_m; }),
      optional_number<C>("structure.back_chamber_width_m", "Back chamber B2", "m", 0.0, 50.0, "B - B1",
                         "width B2 of the back chamber of a double-chamber caisson",
                         [](C& c) -> Real& { return c.structure.back_chamber_width_m; }),
      number<C>("structure.wall_thickness_m", "Wall thickness", "m", 0.0, 5.0,
                "thickness of each perforated wall, in whole particle spacings, at least ceil(2h/dp - 1/2) of them "
                "(4 at h = 2 dp) so that no kernel reaches through (`flumelab geometry` shows it)",
                [](C& c) -> Real& { return c.structure.wall_thickness_m; }),
      number<C>("structure.front_wall_porosity", "Front wall porosity mu", "", 0.0, 0.9,
                "open area over the area of the perforated zone of the front wall (0: a solid plate)",
                [](C& c) -> Real& { return c.structure.front_wall_porosity; }),
      number<C>("structure.middle_wall_porosity", "Middle wall porosity mu", "", 0.0, 0.9,
                "open area over the area of the perforated zone of the middle wall (double chamber)",
                [](C& c) -> Real& { return c.structure.middle_wall_porosity; }),
      optional_number<C>("structure.perforation_bottom_m", "Perforation bottom", "m", 0.0, 20.0,
                         "half the water depth",
                         "height above the bed where the perforated zone of each perforated wall begins; it reaches "
                         "to the wall's top (paper: from half the depth)",
                         [](C& c) -> Real& { return c.structure.perforation_bottom_m; }),
      number<C>("structure.slot_height_m", "Slot height", "m", 0.001, 5.0,
                "height of one slot (horizontal opening through the wall); the builder lays out whole slots and "
                "bars so that the porosity is met within 0.02, and a slot spans at least 3 particle spacings",
                [](C& c) -> Real& { return c.structure.slot_height_m; }),

      optional_number<C>("structure.chamber_fill_m", "Chamber fill", "m", 0.0, 20.0, "water.depth_m",
                         "water level in the chambers (and their slots) at the start, for filling and draining tests",
                         [](C& c) -> Real& { return c.structure.chamber_fill_m; }),

      number<C>("damping.start_x_m", "Damping zone start", "m", 0.0, 1000.0,
                "start of the passive damping zone (0 = none)", [](C& c) -> Real& { return c.damping.start_x_m; }),
      number<C>("damping.end_x_m", "Damping zone end", "m", 0.0, 1000.0, "end of the damping zone (full strength)",
                [](C& c) -> Real& { return c.damping.end_x_m; }),
      number<C>("damping.strength_per_s", "Damping strength", "1/s", 0.0, 1000.0,
                "velocity relaxation rate at the end of the zone, ramped quadratically from its start",
                [](C& c) -> Real& { return c.damping.strength_per_s; }),

      choice<C, PictureFraming>("picture.framing", "Picture framing",
                                {{"flume", PictureFraming::flume}, {"structure", PictureFraming::structure}},
                                "flume: the whole tank; structure: a window of picture.window_length_m ending at the "
                                "tank's end (the structure and the water in front of it)",
                                [](C& c) -> PictureFraming& { return c.picture.framing; }),
      number<C>("picture.window_length_m", "Structure window", "m", 0.1, 1000.0,
                "length of the window shown with framing = \"structure\"",
                [](C& c) -> Real& { return c.picture.window_length_m; }),
      number<C>("picture.speed_max_m_s", "Speed colour range", "m/s", 0.0, 100.0,
                "top of the fixed speed colour range; 0 = from the case (linear wave, or the dam-break column)",
                [](C& c) -> Real& { return c.picture.speed_max_m_s; }),
      choice<C, PressureField>("picture.pressure_field", "Pressure field",
                               {{"particles", PressureField::particles}, {"smooth", PressureField::smooth}},
                               "particles: each fluid particle a disc; smooth: the SPH-interpolated field on a pixel "
                               "grid (Wendland kernel, masked outside the water) under the particles",
                               [](C& c) -> PressureField& { return c.picture.pressure_field; }),
      integer<C>("picture.width_px", "Picture width", 64, 8192, "width of the rendered frames in pixels",
                 [](C& c) -> int& { return c.picture.width_px; }),
      integer<C>("picture.height_px", "Picture height", 64, 8192, "height of the rendered frames in pixels",
                 [](C& c) -> int& { return c.picture.height_px; }),
      choice<C, std::string>("picture.colormap", "Colour map", colormap_choices(),
                             "colour map of the pressure and speed fields",
                             [](C& c) -> std::string& { return c.picture.colormap; }),
      choice<C, ColourRangeMode>("picture.colour_range", "Colour range",
                                 {{"fixed", ColourRangeMode::fixed}, {"automatic", ColourRangeMode::automatic}},
                                 "fixed: one range for every frame of a run, so frames compare; automatic: each "
                                 "frame's own range",
                                 [](C& c) -> ColourRangeMode& { return c.picture.colour_range; }),
      number<C>("picture.pressure_max_kpa", "Pressure colour range", "kPa", 0.0, 10000.0,
                "pressure is coloured from 0 to max (fixed colour range); 0 = rho g d, the still water's pressure "
                "at the bed, rounded up",
                [](C& c) -> Real& { return c.picture.pressure_max_kpa; }),
      number<C>("picture.wave_pressure_max_kpa", "Wave-pressure colour range", "kPa", 0.0, 1000.0,
                "wave pressure (p minus the still-water pressure at the particle's height) is coloured from "
                "-max to +max; 0 = rho g H of the case's wave, rounded up",
                [](C& c) -> Real& { return c.picture.wave_pressure_max_kpa; }),
      number_list<C>("picture.figure_times_s", "Figure times", "s", 0.0, 1000.0,
                     "times of the figure-10 style field pictures and the figure 11-12 velocity charts that "
                     "`flumelab plot` draws; each a multiple of time.snapshot_interval_s (or of "
                     "time.output_interval_s without one)",
                     [](C& c) -> std::vector<Real>& { return c.picture.figure_times_s; }),

      text<C>("analysis.gauge_1", "Gauge 1", "first wave gauge of the reflection analysis (seaward)",
              [](C& c) -> std::string& { return c.analysis.gauge_1; }),
      text<C>("analysis.gauge_2", "Gauge 2", "second wave gauge", [](C& c) -> std::string& { return c.analysis.gauge_2; }),
      text<C>("analysis.gauge_3", "Gauge 3", "third wave gauge (Mansard-Funke); empty for two gauges only",
              [](C& c) -> std::string& { return c.analysis.gauge_3; }),
      number<C>("analysis.window_start_s", "Analysis start", "s", 0.0, 1000.0,
                "start of the analysis window (0 = automatic: after the ramp and the first reflections)",
                [](C& c) -> Real& { return c.analysis.window_start_s; }),
      number<C>("analysis.window_end_s", "Analysis end", "s", 0.0, 1000.0, "end of the analysis window (0 = end of run)",
                [](C& c) -> Real& { return c.analysis.window_end_s; }),

      number<C>("time.duration_s", "Duration", "s", 0.0, 1000.0, "simulated time",
                [](C& c) -> Real& { return c.time.duration_s; }),
      number<C>("time.output_interval_s", "Output interval", "s", 1e-4, 100.0, "time between outputs and probe samples",
                [](C& c) -> Real& { return c.time.output_interval_s; }),
      number<C>("time.snapshot_interval_s", "Snapshot interval", "s", 0.0, 100.0,
                "time between VTU snapshots and rendered frames; 0 = every output; else a whole multiple of "
                "time.output_interval_s (probes keep sampling every output)",
                [](C& c) -> Real& { return c.time.snapshot_interval_s; }),
      number<C>("time.checkpoint_interval_s", "Checkpoint interval", "s", 0.0, 1000.0,
                "simulated time between checkpoints (RUN_DIR/checkpoint.h5, the whole state `run --resume` "
                "continues from); 0 = only at the end of the run and when it is interrupted",
                [](C& c) -> Real& { return c.time.checkpoint_interval_s; }),
  };
}

std::vector<ProbeParameterSpec> make_probe_table() {
  using P = ProbeSpec;
  return {
      text<P>("name", "Name", "unique probe name, used in the CSV column names",
              [](P& p) -> std::string& { return p.name; }),
      choice<P, ProbeKind>("kind", "Kind",
                           {{"wave-gauge", ProbeKind::wave_gauge},
                            {"wave-gauge-line", ProbeKind::wave_gauge_line},
                            {"pressure", ProbeKind::pressure},
                            {"velocity-point", ProbeKind::velocity_point},
                            {"velocity-line", ProbeKind::velocity_line}},
                           "wave-gauge: surface elevation at x; wave-gauge-line: `points` gauges evenly from x_m to "
                           "x_end_m (a standing wave's envelope); pressure: a point on a wall face at height z; "
                           "velocity-point: (u, w) at (x, z); velocity-line: (u, w) at `points` heights from the bed to "
                           "still water",
                           [](P& p) -> ProbeKind& { return p.kind; }),
      text<P>("at", "Place",
              "a named place of the flume instead of x_m: a face (e.g. \"front-wall.seaward\", "
              "\"front-wall.chamber\", \"middle-wall.seaward\", \"back-wall.chamber\", \"right-wall.seaward\") or a "
              "chamber's middle (\"chamber.middle\", \"front-chamber.middle\", \"back-chamber.middle\"); "
              "`flumelab geometry` lists them",
              [](P& p) -> std::string& { return p.at; }),
      number<P>("x_m", "x", "m", -10.0, 1000.0, "x of the probe (the wall face x for pressure probes); not read with `at`",
                [](P& p) -> Real& { return p.x_m; }),
      number<P>("x_end_m", "x end", "m", 0.0, 1000.0, "x of the last gauge of a wave-gauge line",
                [](P& p) -> Real& { return p.x_end_m; }),
      number<P>("z_m", "z", "m", 0.0, 100.0, "height above the bed (pressure and velocity points)",
                [](P& p) -> Real& { return p.z_m; }),
      integer<P>("points", "Points", 2, 1000, "number of points of a velocity line or of gauges of a wave-gauge line",
                 [](P& p) -> int& { return p.points; }),
  };
}

}  // namespace

const std::vector<ParameterSpec>& parameter_table() {
  static const std::vector<ParameterSpec> table = make_table();
  return table;
}

const std::vector<ProbeParameterSpec>& probe_parameter_table() {
  static const std::vector<ProbeParameterSpec> table = make_probe_table();
  return table;
}

}  // namespace flumelab
