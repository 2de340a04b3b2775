// Time-series charts on ImGui draw lists: the gauges and pressure probes as the run records them.
#include "app/gui/probe_plots.hpp"

#include "render/field_renderer.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flumelab {

namespace {

// Colours of the lines (Okabe & Ito's colour-blind safe palette).
ImU32 line_colour(std::size_t k) {
  static const ImU32 palette[] = {IM_COL32(0, 114, 178, 255),  IM_COL32(213, 94, 0, 255),  IM_COL32(0, 158, 115, 255),
                                  IM_COL32(204, 121, 167, 255), IM_COL32(230, 159, 0, 255), IM_COL32(86, 180, 233, 255),
                                  IM_COL32(90, 90, 90, 255),    IM_COL32(240, 228, 66, 255)};
  return palette[k % (sizeof palette / sizeof palette[0])];
}

std::string tick_text(double value, double step) {
  char text[32];
  const int decimals = step >= 1.0 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(value) < 0.5 * step * 1e-6 ? 0.0 : value);
  return text;
}

// "A1_eta_m" -> "A1", "P_front_seaward_p_Pa" -> "P_front_seaward": the probe's name without the
// quantity and unit the axis already says.
std::string legend_name(const std::string& column) {
  for (const char* suffix : {"_eta_m", "_p_Pa", "_u_m_s", "_w_m_s"}) {
    const std::string tail = suffix;
    if (column.size() > tail.size() && column.compare(column.size() - tail.size(), tail.size(), tail) == 0)
      return column.substr(0, column.size() - tail.size());
  }
  return column;
}

}  // namespace

void time_series_chart(const char* id, const ProbeSeries& series, const std::vector<std::size_t>& columns,
                       double time_span, double unit_scale, const std::string& unit, float height) {
  ImGui::PushID(id);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(50.0f, ImGui::GetContentRegionAvail().x);
  ImGui::InvisibleButton("chart", ImVec2(width, height));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float left = 56.0f, bottom = 18.0f, top = 16.0f, right = 24.0f;
  const ImVec2 plot_min(origin.x + left, origin.y + top);
  const ImVec2 plot_max(origin.x + width - right, origin.y + height - bottom);
  draw->AddRectFilled(plot_min, plot_max, IM_COL32(255, 255, 255, 255));
  draw->AddRect(plot_min, plot_max, IM_COL32(120, 120, 120, 255));
  const std::vector<double>* time = series.columns.empty() ? nullptr : &series.columns[0];
  if (!time || time->size() < 2 || columns.empty()) {
    draw->AddText(ImVec2(plot_min.x + 8, plot_min.y + 8), IM_COL32(120, 120, 120, 255), "no samples yet");
    ImGui::PopID();
    return;
  }
  const double t1 = time->back();
  const double t0 = std::max(time->front(), t1 - time_span);
  const std::size_t first = static_cast<std::size_t>(std::lower_bound(time->begin(), time->end(), t0) - time->begin());
  double low = INFINITY, high = -INFINITY;
  for (std::size_t c : columns) {
    if (c >= series.columns.size()) continue;
    const auto& values = series.columns[c];
    for (std::size_t i = first; i < values.size(); ++i)
      if (std::isfinite(values[i])) {
        low = std::min(low, values[i] * unit_scale);
        high = std::max(high, values[i] * unit_scale);
      }
  }
  if (!std::isfinite(low)) low = -1.0, high = 1.0;
  if (high - low < 1e-12) low -= 0.5, high += 0.5;
  const double pad = 0.08 * (high - low);
  low -= pad;
  high += pad;
  const double span = std::max(t1 - t0, 1e-9);
  auto to_screen = [&](double t, double v) {
    return ImVec2(plot_min.x + static_cast<float>((t - t0) / span) * (plot_max.x - plot_min.x),
                  plot_max.y - static_cast<float>((v - low) / (high - low)) * (plot_max.y - plot_min.y));
  };
  // Ticks: about five on each axis, at round numbers.
  const ImU32 grid = IM_COL32(225, 225, 225, 255), label = ImGui::GetColorU32(ImGuiCol_Text);
  const double value_step = round_down_nicely((high - low) / 4.0);
  for (double v = std::ceil(low / value_step) * value_step; v <= high; v += value_step) {
    const ImVec2 p = to_screen(t0, v);
    draw->AddLine(ImVec2(plot_min.x, p.y), ImVec2(plot_max.x, p.y), grid);
    const std::string text = tick_text(v, value_step);
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    draw->AddText(ImVec2(plot_min.x - size.x - 4, p.y - 0.5f * size.y), label, text.c_str());
  }
  const double time_step = round_down_nicely(span / 5.0);
  for (double t = std::ceil(t0 / time_step) * time_step; t <= t1; t += time_step) {
    const ImVec2 p = to_screen(t, low);
    draw->AddLine(ImVec2(p.x, plot_min.y), ImVec2(p.x, plot_max.y), grid);
    const std::string text = tick_text(t, time_step);
    draw->AddText(ImVec2(p.x - 0.5f * ImGui::CalcTextSize(text.c_str()).x, plot_max.y + 2), label, text.c_str());
  }
  draw->AddText(ImVec2(origin.x, origin.y), label, unit.c_str());
  // The lines, at most one point per pixel column.
  draw->PushClipRect(plot_min, plot_max, true);
  const std::size_t count = time->size() - first;
  const std::size_t stride = std::max<std::size_t>(1, count / static_cast<std::size_t>(plot_max.x - plot_min.x));
  std::vector<ImVec2> points;
  float legend_x = plot_min.x + 6;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const std::size_t c = columns[k];
    if (c >= series.columns.size()) continue;
    points.clear();
    const auto& values = series.columns[c];
    for (std::size_t i = first; i < values.size() && i < time->size(); i += stride)
      if (std::isfinite(values[i])) points.push_back(to_screen((*time)[i], values[i] * unit_scale));
    if (points.size() >= 2) draw->AddPolyline(points.data(), static_cast<int>(points.size()), line_colour(k), 0, 1.5f);
    const std::string name = legend_name(c < series.names.size() ? series.names[c] : "?");
    draw->AddLine(ImVec2(legend_x, plot_min.y + 10), ImVec2(legend_x + 14, plot_min.y + 10), line_colour(k), 2.0f);
    draw->AddText(ImVec2(legend_x + 17, plot_min.y + 3), IM_COL32(40, 40, 40, 255), name.c_str());
    legend_x += 24 + ImGui::CalcTextSize(name.c_str()).x;
  }
  draw->PopClipRect();
  ImGui::PopID();
}

}  // namespace flumelab
