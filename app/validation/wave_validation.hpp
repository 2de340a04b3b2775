// The paper's wave validation cases (sections 2.2 and 2.3) against linear theory and fully nonlinear
// potential flow: standing-wave surface ranges at nodes and antinodes (phase-averaged, in a window
// the travel times show free of the fronts and of the paddle's answer to the reflection), the
// incident height before the reflection arrives, its loss along the flume, the maximum wave
// pressure on the caisson face, and the 2.2 standing wave in a closed tank.
#pragma once
#include "app/validation/validation_cases.hpp"
#include "engine/analysis/record_statistics.hpp"

namespace flumelab {

struct WaveValidationTolerances {
  double antinode_range = 0.03;       // relative to the fully nonlinear full reflection's range (2H unmeasured)
  double node_range = 0.15;           // node range / 2H must stay below this
  double incident_height = 0.05;      // relative to H
  double pressure = 0.06;             // relative to the linear-theory maxima (the paper's target)
  double nonlinear_pressure = 0.06;   // relative to the fully nonlinear potential-flow maxima
  double decay_per_metre = 0.05;      // relative incident-height loss per metre
  // Progressive wave on a beach: the height loss per metre along the flume. 2 %/m over the 2.5-3.5 m
  // between paddle and structure in the paper's flumes keeps the incident height within the 5 % above.
  double progressive_decay_per_metre = 0.02;
  // 40 periods of the section-2.2 standing wave: the mean antinode range of periods 30-40 against
  // periods 10-20, and the water's area at the end against the start.
  double long_run_antinode = 0.03;
  double long_run_area = 0.005;
  // The closed tank's standing wave against fully nonlinear potential flow: the period (the surface
  // range near the walls is judged at antinode_range).
  double sloshing_period = 0.01;
};

// Runs the case into run_directory (replacing what is there), or with `reuse` measures a finished
// run already there whose preset simulates what config does (the [analysis] section may differ:
// it changes what is measured, not the run).
void run_or_reuse(const CaseConfig& config, const std::string& run_directory, bool quiet, bool reuse);

// Runs the case into run_directory (overwritten) and measures it; with `reuse`, a finished run already
// there whose preset.toml is exactly this case's is measured instead of being run again.
std::vector<ValidationRow> validate_standing_wave(const CaseConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tolerances, bool quiet,
                                                  bool reuse = false);
// The section-2.2 case run for 40 periods (time.duration_s >= 40 T): the antinodes' ranges of periods
// 30-40 against periods 10-20, and the water's area at the end against the start.
std::vector<ValidationRow> validate_long_standing_wave(const CaseConfig& config, const std::string& run_directory,
                                                       const WaveValidationTolerances& tolerances, bool quiet,
                                                       bool reuse = false);
// `reference`, if given, receives the fully nonlinear maxima of the standing wave of range 2H (height
// above the bed m, Pa), for the charts (which `flumelab plot` draws alone too). Where a gauge at the
// face measured the standing wave's range, the rows judge against the exact standing wave of that
// range instead, and report the range-2H maxima.
std::vector<ValidationRow> validate_wall_pressure(const CaseConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tolerances, bool quiet,
                                                  bool reuse = false,
                                                  std::vector<std::pair<double, double>>* reference = nullptr);

// The section 2.2 waves on a beach (passive damping zone, no structure, no absorption): the wave
// height at every gauge against H, and its loss per metre along the flume (least-squares line
// through the gauges' heights, relative to the line's value at the first gauge).
std::vector<ValidationRow> validate_progressive_wave(const CaseConfig& config, const std::string& run_directory,
                                                     const WaveValidationTolerances& tolerances, bool quiet,
                                                     bool reuse = false);

// The section-2.2 standing wave without paddle or caisson: the first sloshing mode of a closed tank
// started flat with the linear mode's velocity (water.sloshing_velocity_m_s), against the same start
// in fully nonlinear potential flow (nonlinear_standing_wave.hpp) at the same gauges: the surface
// range and period near the walls over the whole periods of the run. An exact inviscid reference for
// the SPH's steep standing wave and its walls, with no wavemaker, absorber or reflection analysis.
std::vector<ValidationRow> validate_sloshing_tank(const CaseConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tolerances, bool quiet,
                                                  bool reuse = false);
// The same tank for 40 periods (time.duration_s >= 41 linear periods): the range at the wall gauge of
// periods 30-40 against periods 10-20, judged against the inviscid reference's own ratio, the
// period late in the run, and the water's area at the end. With no paddle or absorber to feed the
// wave, this measures what the scheme itself loses over a run as long as the paper's study cases.
std::vector<ValidationRow> validate_long_sloshing_tank(const CaseConfig& config, const std::string& run_directory,
                                                       const WaveValidationTolerances& tolerances, bool quiet,
                                                       bool reuse = false);

}  // namespace flumelab
