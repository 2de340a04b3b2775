// A case's pictures: titles, frame options from the [picture] section, views of the particles.
#include "app/visual/case_pictures.hpp"

#include "app/case/flume_layout.hpp"
#include "engine/waves/linear_wave_theory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flumelab {

namespace {

std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace

std::string case_title(const CaseConfig& config) {
  std::string title = config.case_info.name + ":";
  if (config.wavemaker.type != WavemakerType::none) {
    title += " T = " + format_value(config.wavemaker.period_s) + " s, H = " + format_value(config.wavemaker.height_m) +
             " m,";
  }
  title += " d = " + format_value(config.water.depth_m) + " m";
  return title;
}

FrameOptions case_frame_options(const CaseConfig& config, FrameOptions options) {
  if (!options.framing && config.picture.framing == PictureFraming::structure) {
    // The window ends one boundary thickness past the tank's end and takes the full height.
    const double dp = config.sph.dp_m;
    const double wall = (boundary_layer_count(config.sph) + 1) * dp;
    FramingWindow window;
    window.x_max = config.tank.length_m + wall;
    window.x_min = std::max(-wall, config.tank.length_m - config.picture.window_length_m);
    window.z_min = -wall;
    window.z_max = std::max(config.tank.height_m,
                            config.structure.type == StructureType::none ? 0.0 : config.structure.height_m);
    options.framing = window;
  }
  if (config.picture.pressure_field == PressureField::smooth) options.smooth_pressure = true;
  options.width = config.picture.width_px;
  options.height = config.picture.height_px;
  options.colormap = config.picture.colormap;
  if (config.picture.colour_range == ColourRangeMode::automatic) {
    options.pressure_range.mode = RangeMode::automatic;
    options.speed_range.mode = RangeMode::automatic;
    options.wave_pressure_range.mode = RangeMode::automatic;
  }
  if (config.picture.pressure_max_kpa > 0.0 && options.pressure_range.mode == RangeMode::fixed &&
      std::isnan(options.pressure_range.maximum)) {
    options.pressure_range.minimum = 0.0;
    options.pressure_range.maximum = config.picture.pressure_max_kpa;
  }
  ColourRange& wave_range = options.wave_pressure_range;
  if (wave_range.mode == RangeMode::fixed && std::isnan(wave_range.maximum)) {
    // +-rho g H: the wave pressure at still water under a crest of height H at a wall (a standing
    // wave's antinode); more where the waves run up or slam.
    double top = config.picture.wave_pressure_max_kpa;
    if (!(top > 0.0) && config.wavemaker.type != WavemakerType::none && config.wavemaker.height_m > 0.0)
      top = round_up_nicely(config.physics.rest_density_kg_m3 * config.physics.gravity_m_s2 * config.wavemaker.height_m /
                            1000.0);
    if (top > 0.0) {
      wave_range.minimum = -top;
      wave_range.maximum = top;
    }
  }
  ColourRange& speed = options.speed_range;
  if (speed.mode != RangeMode::fixed || !std::isnan(speed.maximum)) return options;
  if (config.picture.speed_max_m_s > 0.0) {
    speed.minimum = 0.0;
    speed.maximum = config.picture.speed_max_m_s;
    return options;
  }
  if (config.wavemaker.type == WavemakerType::none) {
    // A collapsing column (dam break): the free-fall speed of its height, sqrt(2 g d).
    if (config.water.column_width_m > 0.0) {
      speed.minimum = 0.0;
      speed.maximum = round_up_nicely(std::sqrt(2.0 * config.physics.gravity_m_s2 * config.water.depth_m));
    }
    return options;
  }
  try {
    const LinearWave wave = make_linear_wave(config.wavemaker.period_s, config.wavemaker.height_m,
                                             config.water.depth_m, config.physics.gravity_m_s2);
    speed.minimum = 0.0;
    speed.maximum = round_up_nicely(wave.height * wave.angular_frequency / std::tanh(wave.kd()));
  } catch (const std::invalid_argument&) {
    // No wave to scale by: the renderer's default range.
  }
  return options;
}

double still_water_line(const CaseConfig& config) {
  return config.water.column_width_m > 0.0 ? std::nan("") : config.water.depth_m;
}

FieldView simulation_view(const Simulation& simulation, const std::string& title, double still_water_level) {
  const ParticleFields& fields = simulation.particles();
  FieldView view;
  view.time = simulation.time();
  view.count = fields.size();
  view.position = fields.position.data();
  view.velocity = fields.velocity.data();
  view.pressure = fields.pressure.data();
  view.density = fields.density.data();
  view.kind = kind_bytes(fields.kind.data());
  view.particle_spacing = simulation.particle_spacing();
  view.smoothing_length = simulation.smoothing_length();
  view.still_water_level = still_water_level;
  view.title = title;
  return view;
}

const char* frame_style_name(FrameStyle style) {
  switch (style) {
    case FrameStyle::pressure: return "pressure";
    case FrameStyle::velocity: return "velocity";
    case FrameStyle::side_by_side: return "panel";
    case FrameStyle::wave_pressure: return "wave_pressure";
    case FrameStyle::speed: return "speed";
  }
  return "frame";
}

bool parse_frame_style(const std::string& name, FrameStyle* style) {
  if (name == "pressure") *style = FrameStyle::pressure;
  else if (name == "velocity") *style = FrameStyle::velocity;
  else if (name == "panel" || name == "side-by-side") *style = FrameStyle::side_by_side;
  else if (name == "wave-pressure" || name == "wave_pressure") *style = FrameStyle::wave_pressure;
  else if (name == "speed") *style = FrameStyle::speed;
  else return false;
  return true;
}

std::string frame_file_name(FrameStyle style, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%05d.png", frame_style_name(style), index);
  return name;
}

const std::vector<FrameStyle>& all_frame_styles() {
  static const std::vector<FrameStyle> styles = {FrameStyle::pressure, FrameStyle::velocity, FrameStyle::side_by_side,
                                                 FrameStyle::wave_pressure, FrameStyle::speed};
  return styles;
}

std::vector<std::string> frame_style_words() {
  std::vector<std::string> words;
  for (FrameStyle style : all_frame_styles()) {
    std::string word = frame_style_name(style);
    std::replace(word.begin(), word.end(), '_', '-');
    words.push_back(word);
  }
  return words;
}

std::string frame_style_list(const std::string& last_joiner) {
  const std::vector<std::string> words = frame_style_words();
  std::string text;
  for (std::size_t k = 0; k < words.size(); ++k)
    text += (k == 0 ? "" : (k + 1 == words.size() ? last_joiner : ", ")) + words[k];
  return text;
}

const char* frame_style_label(FrameStyle style) {
  switch (style) {
    case FrameStyle::pressure: return "pressure p (kPa)";
    case FrameStyle::velocity: return "velocity: arrows coloured by speed |u| (m/s)";
    case FrameStyle::side_by_side: return "pressure and velocity side by side";
    case FrameStyle::wave_pressure: return "wave pressure p - rho g (SWL - z) (kPa)";
    case FrameStyle::speed: return "speed |u| (m/s)";
  }
  return "frame";
}

FieldSnapshot simulation_snapshot(const Simulation& simulation, const std::string& title, double still_water_level) {
  const FieldView view = simulation_view(simulation, title, still_water_level);
  FieldSnapshot snapshot;
  snapshot.time = view.time;
  snapshot.position.assign(view.position, view.position + view.count);
  snapshot.velocity.assign(view.velocity, view.velocity + view.count);
  snapshot.pressure.assign(view.pressure, view.pressure + view.count);
  snapshot.density.assign(view.density, view.density + view.count);
  snapshot.kind.assign(view.kind, view.kind + view.count);
  snapshot.particle_spacing = view.particle_spacing;
  snapshot.smoothing_length = view.smoothing_length;
  snapshot.still_water_level = view.still_water_level;
  snapshot.title = view.title;
  return snapshot;
}

}  // namespace flumelab
