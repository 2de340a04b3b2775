// Validation of the structure layer's plates: a plate with water on both sides keeps each side's
// hydrostatics (no mixing through the plate, no particle crossing it), and a chamber drains through
// a slot by the unsteady orifice law with a discharge coefficient in the textbook range.
#pragma once
#include "app/validation/validation_cases.hpp"

#include <string>
#include <vector>

namespace flumelab {

// A chart of a validation case, drawn by the command (this library has no renderer).
struct FigureSeries {
  std::string name;
  std::vector<double> x, y;
  bool dashed = false;   // a reference (theory) rather than a measurement
  bool points = false;
};
struct ValidationFigure {
  std::string file;      // PNG name in the case's directory
  std::string title, x_title, y_title;
  std::vector<FigureSeries> series;
};
struct StructureValidation {
  std::vector<ValidationRow> rows;
  std::vector<ValidationFigure> figures;
};

// Runs a preset whose structure is a plate between two water levels (presets/validation-plate.toml)
// for time.duration_s and averages its pressure probes over the last second: each against the
// hydrostatic pressure of its own side's water (1 %), the particles that crossed the plate (none),
// the two levels (held within 0.5 mm). The figure: pressure along both faces against both sides'
// hydrostatics.
StructureValidation validate_two_level_plate(const CaseConfig& config, bool quiet);

// Runs a chamber filled higher than the sea (presets/validation-slot-drain.toml) and fits the
// unsteady orifice law to its record: C within 0.725 +- 17 % (0.60-0.85: the textbook range from
// 0.61 for a sharp slot to 0.80 for a short tube where the jet reattaches, the top widened for
// free-slip walls that take no friction in the slot), the fit's R^2 >= 0.9, the volume kept; then the
// same tank with porosity 0 must hold its levels (0.5 mm) for `hold_duration_s` (negative: the
// drain's time.duration_s).
StructureValidation validate_slot_drain(const CaseConfig& config, bool quiet, double hold_duration_s = -1.0);

}  // namespace flumelab
