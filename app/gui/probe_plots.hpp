// Live charts of probe series in the GUI, drawn with ImGui's draw lists (no second plotting library).
#pragma once
#include "app/case/probe_series.hpp"

#include <string>
#include <vector>

namespace flumelab {

// The last `time_span` seconds of the chosen columns of `series` (column 0 is time): axes with
// round ticks, one coloured line per column, a legend of the column names. `unit_scale` multiplies
// the values (1000 for m -> mm, 0.001 for Pa -> kPa) and `unit` labels the vertical axis.
void time_series_chart(const char* id, const ProbeSeries& series, const std::vector<std::size_t>& columns,
                       double time_span, double unit_scale, const std::string& unit, float height);

}  // namespace flumelab
