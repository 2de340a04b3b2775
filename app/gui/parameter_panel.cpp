// ImGui widgets from the parameter table: one widget per declared key, by its type.
#include "app/gui/parameter_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace flumelab {

namespace {

std::string widget_label(const ParameterSpec& spec) {
  std::string label = spec.label;
  if (!spec.unit.empty()) label += " (" + spec.unit + ")";
  return label + "##" + spec.key;
}

void describe(const ParameterSpec& spec) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
  ImGui::TextUnformatted(spec.key.c_str());
  ImGui::Separator();
  ImGui::TextUnformatted(spec.description.c_str());
  ImGui::TextDisabled("allowed: %s", spec.allowed().c_str());
  if (spec.optional()) ImGui::TextDisabled("unset: %s", spec.automatic.c_str());
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

// A text field that writes through set_from_text (lists, text); the buffer shows the value as
// written in presets.
bool text_widget(const ParameterSpec& spec, CaseConfig& config, const std::string& label) {
  std::string value = spec.value_string(config);
  if (spec.type == ParameterType::text && value.size() >= 2 && value.front() == '"') value = value.substr(1, value.size() - 2);
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%s", value.c_str());
  if (!ImGui::InputText(label.c_str(), buffer, sizeof buffer)) return false;
  return spec.set_from_text(config, buffer).empty();
}

}  // namespace

bool parameter_widget(const ParameterSpec& spec, CaseConfig& config) {
  const std::string label = widget_label(spec);
  bool changed = false;
  switch (spec.type) {
    case ParameterType::number: {
      Real& value = spec.number(config);
      if (spec.optional()) {
        bool automatic = std::isnan(value);
        const std::string box = "auto##auto-" + spec.key;
        if (ImGui::Checkbox(box.c_str(), &automatic)) {
          value = automatic ? std::nan("") : std::clamp<Real>(0.5 * (spec.minimum + spec.maximum), spec.minimum,
                                                                spec.maximum);
          changed = true;
        }
        describe(spec);
        ImGui::SameLine();
        if (automatic) {
          ImGui::BeginDisabled();
          double shown = 0.0;
          ImGui::InputDouble(label.c_str(), &shown, 0.0, 0.0, spec.automatic.c_str());
          ImGui::EndDisabled();
          describe(spec);
          return changed;
        }
      }
      double shown = value;
      if (ImGui::InputDouble(label.c_str(), &shown, 0.0, 0.0, "%.6g")) {
        value = shown;
        changed = true;
      }
      break;
    }
    case ParameterType::integer: {
      int& value = spec.integer(config);
      changed = ImGui::InputInt(label.c_str(), &value);
      break;
    }
    case ParameterType::choice: {
      const int current = spec.choice_index(config);
      const char* shown = current >= 0 && current < static_cast<int>(spec.choices.size())
                              ? spec.choices[current].c_str() : "?";
      if (ImGui::BeginCombo(label.c_str(), shown)) {
        for (int k = 0; k < static_cast<int>(spec.choices.size()); ++k) {
          const bool selected = k == current;
          if (ImGui::Selectable(spec.choices[k].c_str(), selected) && !selected) {
            spec.set_choice_index(config, k);
            changed = true;
          }
          if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
      }
      break;
    }
    case ParameterType::text:
    case ParameterType::number_list:
      changed = text_widget(spec, config, label);
      break;
  }
  describe(spec);
  const std::string problem = spec.check(config);
  if (!problem.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.25f, 0.2f, 1.0f));
    ImGui::TextWrapped("%s", problem.c_str());
    ImGui::PopStyleColor();
  }
  return changed;
}

bool parameter_widgets(const std::vector<std::string>& keys, CaseConfig& config) {
  bool changed = false;
  for (const std::string& key : keys)
    if (const ParameterSpec* spec = find_parameter(key)) changed |= parameter_widget(*spec, config);
  return changed;
}

bool all_parameter_widgets(CaseConfig& config, const std::vector<std::string>& skip_sections) {
  bool changed = false;
  const auto& table = parameter_table();
  for (std::size_t k = 0; k < table.size();) {
    const std::string section = table[k].section();
    std::size_t end = k;
    while (end < table.size() && table[end].section() == section) ++end;
    const bool skipped = std::find(skip_sections.begin(), skip_sections.end(), section) != skip_sections.end();
    if (!skipped && ImGui::TreeNode(("[" + section + "]").c_str())) {
      for (std::size_t j = k; j < end; ++j) changed |= parameter_widget(table[j], config);
      ImGui::TreePop();
    }
    k = end;
  }
  return changed;
}

const std::vector<std::string>& main_panel_keys() {
  static const std::vector<std::string> keys = {
      "wavemaker.period_s",        "wavemaker.height_m",         "water.depth_m",
      "sph.dp_m",                  "structure.type",             "structure.chamber_width_m",
      "structure.front_chamber_width_m", "structure.front_wall_porosity", "structure.middle_wall_porosity",
      "time.duration_s"};
  return keys;
}

const std::vector<std::string>& view_panel_keys() {
  static const std::vector<std::string> keys = {
      "picture.colormap", "picture.colour_range", "picture.framing", "picture.window_length_m",
      "picture.pressure_max_kpa", "picture.speed_max_m_s", "picture.wave_pressure_max_kpa", "picture.pressure_field"};
  return keys;
}

}  // namespace flumelab
