// ImGui widgets generated from the parameter table (app/case/parameters.hpp): the same keys,
// labels, units, ranges and descriptions that presets and their error messages use.
#pragma once
#include "app/case/parameters.hpp"

#include <string>
#include <vector>

namespace flumelab {

// One key's widget: a number, integer, text or list field, or a combo box of the choices; the
// label says the unit, the tooltip the description and the allowed range, and a value out of
// range is named in red below. Returns true when the value changed.
bool parameter_widget(const ParameterSpec& spec, CaseConfig& config);

// The widgets of `keys` in that order (keys not in the table are skipped). True when one changed.
bool parameter_widgets(const std::vector<std::string>& keys, CaseConfig& config);

// Every key of the table, one collapsible group per section (sections in `skip` left out).
bool all_parameter_widgets(CaseConfig& config, const std::vector<std::string>& skip_sections);

// The keys of the main panel: wave, depth, resolution, structure.
const std::vector<std::string>& main_panel_keys();
// The [picture] keys the field view reads live (its size follows the window).
const std::vector<std::string>& view_panel_keys();

}  // namespace flumelab
