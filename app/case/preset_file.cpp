// Preset files in TOML (toml++), read and written by walking the parameter tables.
#include "app/case/preset_file.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace flumelab {

namespace {

std::string location(const std::string& source, const toml::source_region& region) {
  std::ostringstream s;
  s << source;
  if (region.begin.line > 0) s << ":" << region.begin.line;
  return s.str();
}

// Reads one value into `target` through its table entry; problems go to `errors`.
template <class Target>
void read_value(const Parameter<Target>& spec, const std::string& shown_key, const toml::node& node, Target& target,
                const std::string& source, std::vector<std::string>& errors) {
  const std::string where = location(source, node.source()) + ": key '" + shown_key + "'";
  switch (spec.type) {
    case ParameterType::number:
      if (auto v = node.value<double>(); v && (node.is_floating_point() || node.is_integer())) {
        Target copy = target;
        spec.number(copy) = *v;
        const std::string problem = spec.check(copy);
        if (problem.empty())
          spec.number(target) = *v;
        else
          errors.push_back(where + ": " + problem);
      } else {
        errors.push_back(where + " must be a number in " + spec.allowed());
      }
      break;
    case ParameterType::integer:
      if (auto v = node.as_integer()) {
        Target copy = target;
        spec.integer(copy) = static_cast<int>(v->get());
        const std::string problem = v->get() > 2147483647LL || v->get() < -2147483647LL ? "value is too large"
                                                                                        : spec.check(copy);
        if (problem.empty())
          spec.integer(target) = static_cast<int>(v->get());
        else
          errors.push_back(where + ": " + problem + " (allowed " + spec.allowed() + ")");
      } else {
        errors.push_back(where + " must be an integer in " + spec.allowed());
      }
      break;
    case ParameterType::text:
      if (auto v = node.as_string())
        spec.text(target) = v->get();
      else
        errors.push_back(where + " must be a string");
      break;
    case ParameterType::choice:
      if (auto v = node.as_string()) {
        const std::string problem = spec.set_from_text(target, v->get());
        if (!problem.empty()) errors.push_back(where + ": " + problem);
      } else {
        errors.push_back(where + " must be a string, " + spec.allowed());
      }
      break;
    case ParameterType::number_list: {
      const toml::array* array = node.as_array();
      std::vector<Real> values;
      bool numeric = array != nullptr;
      if (array)
        for (const toml::node& element : *array) {
          if (auto v = element.value<double>(); v && (element.is_floating_point() || element.is_integer()))
            values.push_back(*v);
          else
            numeric = false;
        }
      if (!numeric) {
        errors.push_back(where + " must be " + spec.allowed() + ", e.g. [6.54, 6.96]");
        break;
      }
      Target copy = target;
      spec.numbers(copy) = values;
      const std::string problem = spec.check(copy);
      if (problem.empty())
        spec.numbers(target) = values;
      else
        errors.push_back(where + ": " + problem);
      break;
    }
  }
}

// [[probe]] tables: each key from the probe parameter table.
void read_probes(const toml::node& node, CaseConfig& config, const std::string& source,
                 std::vector<std::string>& errors) {
  const toml::array* array = node.as_array();
  if (!array) {
    errors.push_back(location(source, node.source()) + ": 'probe' must be written as [[probe]] tables");
    return;
  }
  for (const toml::node& element : *array) {
    const toml::table* table = element.as_table();
    if (!table) {
      errors.push_back(location(source, element.source()) + ": each [[probe]] must be a table");
      continue;
    }
    ProbeSpec probe;
    for (auto&& [key_name, value] : *table) {
      const std::string key(key_name.str());
      const ProbeParameterSpec* spec = find_probe_parameter(key);
      if (!spec) {
        std::string known;
        for (const auto& p : probe_parameter_table()) known += (known.empty() ? "" : ", ") + p.key;
        errors.push_back(location(source, value.source()) + ": unknown key 'probe." + key + "' (keys of [[probe]]: " +
                         known + ")");
        continue;
      }
      read_value(*spec, "probe." + key, value, probe, source, errors);
    }
    config.probes.push_back(probe);
  }
}

toml::table parse_toml(const std::string& text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source_name << ":" << e.source().begin.line << ": TOML syntax error: " << e.description();
    throw PresetError(m.str());
  }
}

// The line of each key the text sets ("time.duration_s" -> 12; "probe[2].x_m" for [[probe]] tables).
std::map<std::string, int> key_lines(const toml::table& root) {
  std::map<std::string, int> lines;
  for (auto&& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    if (const toml::table* table = section_node.as_table()) {
      for (auto&& [key, node] : *table) lines[section + "." + std::string(key.str())] = static_cast<int>(node.source().begin.line);
    } else if (const toml::array* array = section_node.as_array()) {
      for (std::size_t k = 0; k < array->size(); ++k)
        if (const toml::table* probe = (*array)[k].as_table())
          for (auto&& [key, node] : *probe)
            lines["probe[" + std::to_string(k + 1) + "]." + std::string(key.str())] = static_cast<int>(node.source().begin.line);
    }
  }
  return lines;
}

// The preset's keys read into a config, without the whole-config checks.
CaseConfig read_preset_text(const std::string& text, const std::string& source_name) {
  toml::table root = parse_toml(text, source_name);
  CaseConfig config;
  std::vector<std::string> errors;
  std::set<std::string> sections;
  for (const auto& p : parameter_table()) sections.insert(p.section());
  for (auto&& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    if (section == "probe") {
      read_probes(section_node, config, source_name, errors);
      continue;
    }
    if (!sections.count(section)) {
      std::string known;
      for (const auto& s : sections) known += (known.empty() ? "" : ", ") + s;
      known += ", [[probe]]";
      errors.push_back(location(source_name, section_node.source()) + ": unknown section '" + section +
                       "' (known sections: " + known + ")");
      continue;
    }
    const toml::table* table = section_node.as_table();
    if (!table) {
      errors.push_back(location(source_name, section_node.source()) + ": '" + section + "' must be a table [" +
                       section + "]");
      continue;
    }
    for (auto&& [key, node] : *table) {
      const std::string full = section + "." + std::string(key.str());
      const ParameterSpec* spec = find_parameter(full);
      if (!spec) {
        std::string known;
        for (const auto& p : parameter_table())
          if (p.section() == section) known += (known.empty() ? "" : ", ") + p.name();
        errors.push_back(location(source_name, node.source()) + ": unknown key '" + full + "' (keys of [" + section +
                         "]: " + known + ")");
        continue;
      }
      read_value(*spec, full, node, config, source_name, errors);
    }
  }
  if (!errors.empty()) {
    std::string message;
    for (const auto& e : errors) message += (message.empty() ? "" : "\n") + e;
    throw PresetError(message);
  }
  return config;
}

}  // namespace

namespace {

// Each problem as "SOURCE:LINE: key 'K': ..." where the text sets K (or its probe), "SOURCE: key ..."
// for a key left at its default, "--set K=V: ..." for one set on the command line.
void throw_problems(const std::vector<ConfigProblem>& problems, const std::string& source_name,
                    const std::map<std::string, int>& lines, const std::vector<std::string>& overrides) {
  if (problems.empty()) return;
  std::string message;
  for (const auto& p : problems) {
    std::string where = source_name;
    std::string lookup = p.key;
    // "probe[2] 'G2'.x_m" names the probe; the line table knows it as "probe[2].x_m".
    if (const std::size_t quote = lookup.find(" '"); lookup.rfind("probe[", 0) == 0 && quote != std::string::npos) {
      const std::size_t end = lookup.find('\'', quote + 2);
      lookup = lookup.substr(0, quote) + (end != std::string::npos ? lookup.substr(end + 1) : std::string());
    }
    for (const auto& o : overrides)
      if (o.rfind(p.key + "=", 0) == 0) where = "--set " + o;
    if (where == source_name) {
      auto line = lines.find(lookup);
      if (line == lines.end() && lookup.rfind("probe[", 0) == 0)  // the probe's first key
        for (auto it = lines.begin(); it != lines.end(); ++it)
          if (it->first.rfind(lookup.substr(0, lookup.find(']') + 1), 0) == 0 &&
              (line == lines.end() || it->second < line->second))
            line = it;
      if (line != lines.end()) where += ":" + std::to_string(line->second);
    }
    message += (message.empty() ? "" : "\n") + where + ": key '" + p.key + "': " + p.message;
  }
  throw PresetError(message);
}

constexpr std::uintmax_t largest_preset_bytes = 1 << 20;

// The text of a preset file, refusing what is not one before reading it.
std::string read_preset_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) throw PresetError(path + ": no such preset file");
  if (fs::is_directory(status))
    throw PresetError(path + ": is a folder, not a preset file (a TOML file such as presets/fig10.toml)");
  if (!fs::is_regular_file(status))
    throw PresetError(path + ": is not a regular file (a device or a pipe): a preset is a TOML text file");
  const std::uintmax_t size = fs::file_size(path, error);
  if (error || size > largest_preset_bytes)
    throw PresetError(path + ": is " + std::to_string(size) + " bytes: a preset is a few kilobytes of TOML (at most " +
                      std::to_string(largest_preset_bytes) + " bytes)");
  std::ifstream in(path);
  if (!in) throw PresetError(path + ": cannot open the preset file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

CaseConfig parse_preset(const std::string& text, const std::string& source_name) {
  CaseConfig config = read_preset_text(text, source_name);
  throw_problems(validate_config(config), source_name, key_lines(parse_toml(text, source_name)), {});
  return config;
}

void check_config(const CaseConfig& config, const std::string& source_name) {
  throw_problems(validate_config(config), source_name, {}, {});
}

CaseConfig load_preset(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = read_preset_file(path);
  const toml::table root = parse_toml(text, path);
  if (root.empty())
    throw PresetError(path + ": holds no settings (an empty file, or comments only); a preset sets at least "
                      "[case] name and the tank; see presets/ for examples, or `flumelab run presets/fig10.toml`");
  CaseConfig config = read_preset_text(text, path);
  apply_overrides(config, overrides, "--set");
  throw_problems(validate_config(config), path, key_lines(root), overrides);
  return config;
}

CaseConfig load_preset(const std::string& path) { return load_preset(path, {}); }

namespace {

template <class Target>
void write_key(std::ostringstream& out, const Parameter<Target>& p, const Target& target, const std::string& name) {
  const std::string value = p.value_string(target);
  if (value.empty()) {  // an unset optional number
    out << "# " << name << " unset: " << p.automatic << "   # " << p.label;
    if (!p.unit.empty()) out << " (" << p.unit << ")";
    out << "; " << p.allowed() << "\n";
    return;
  }
  out << name << " = " << value << "   # " << p.label;
  if (!p.unit.empty()) out << " (" << p.unit << ")";
  if (p.type != ParameterType::text) out << "; " << p.allowed();
  out << "\n";
}

}  // namespace

std::string write_preset(const CaseConfig& config) {
  std::ostringstream out;
  out << "# flumelab preset, written with every key (as run).\n";
  std::string current;
  for (const auto& p : parameter_table()) {
    if (p.section() != current) {
      current = p.section();
      out << "\n[" << current << "]\n";
    }
    write_key(out, p, config, p.name());
  }
  for (const auto& probe : config.probes) {
    out << "\n[[probe]]\n";
    for (const auto& p : probe_parameter_table()) {
      if (p.key == "at" && probe.at.empty()) continue;
      if (p.key == "x_m" && !probe.at.empty()) continue;
      write_key(out, p, probe, p.key);
    }
  }
  return out.str();
}

}  // namespace flumelab
