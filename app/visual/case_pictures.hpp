// A case's pictures without a renderer of their own: titles, frame options, the still-water line,
// the simulation's particles as a FieldView, and the frame styles' names. Shared by the headless
// commands and the GUI (no OSMesa here).
#pragma once
#include "app/case/case_config.hpp"

#include "engine/sph/simulation.hpp"

#include "render/field_renderer.hpp"
#include "render/field_snapshot.hpp"

#include <string>
#include <vector>

namespace flumelab {

// Title of a case's pictures: "name: T = 0.8 s, H = 0.08 m, d = 0.4 m" for wave cases,
// "name: d = 0.4 m" otherwise.
std::string case_title(const CaseConfig& config);

// Frame options for a case (preset section [picture]): framing "structure" gives a window of
// picture.window_length_m ending at the tank's end. An unset fixed speed range becomes
// picture.speed_max_m_s when set; else, for wave cases, 0 .. the linear standing wave's surface
// speed H omega / tanh(kd) rounded up (the renderer's own default, taken from the still water of
// the first frame, would clip every wave), and for a dam break 0 .. sqrt(2 g d) rounded up.
// Pressure: 0 .. picture.pressure_max_kpa when set, else the renderer's default, 0 .. rho g d
// rounded up. Wave pressure: -r .. r with r = picture.wave_pressure_max_kpa, else rho g H of the
// case's wave rounded up.
FrameOptions case_frame_options(const CaseConfig& config, FrameOptions options = {});

// The still-water line of a case's pictures: the depth, or NaN for a dam break's column.
double still_water_line(const CaseConfig& config);

// The simulation's current particles as render's FieldView: pointers into ParticleFields (no
// copies), dp, h and the still-water line. Valid until the simulation steps.
FieldView simulation_view(const Simulation& simulation, const std::string& title, double still_water_level);

// The styles of a frame and their file names: pressure_00042.png, velocity_00042.png, panel_00042.png,
// wave_pressure_00042.png.
const char* frame_style_name(FrameStyle style);
// What a style shows, for menus and legends ("pressure p (kPa)"); the GUI's field selector lists
// all_frame_styles() with these labels.
const char* frame_style_label(FrameStyle style);
// Parses "pressure", "velocity", "panel" (also "side-by-side"), "wave-pressure" (also
// "wave_pressure"); false for anything else.
bool parse_frame_style(const std::string& name, FrameStyle* style);
std::string frame_file_name(FrameStyle style, int index);
const std::vector<FrameStyle>& all_frame_styles();
// The styles as command lines write them ("pressure", "velocity", "panel", "wave-pressure",
// "speed"), from all_frame_styles(); parse_frame_style accepts each.
std::vector<std::string> frame_style_words();
// "pressure, velocity, panel, wave-pressure or speed" for messages.
std::string frame_style_list(const std::string& last_joiner = " or ");

// An owning copy of the simulation's current particles (what simulation_view points at).
FieldSnapshot simulation_snapshot(const Simulation& simulation, const std::string& title, double still_water_level);

}  // namespace flumelab
