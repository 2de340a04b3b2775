// Parameter tables: type names, allowed ranges, values as TOML literals and from `--set` text.
#include "app/case/parameters.hpp"
#include "app/case/quoted_text.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>

namespace flumelab {

std::string format_number(Real v) {
  // The fewest significant digits that read back as the same double (0.4, not 0.40000000000000002).
  std::string out;
  for (int digits = 1; digits <= std::numeric_limits<Real>::max_digits10; ++digits) {
    std::ostringstream s;
    s << std::setprecision(digits) << v;
    out = s.str();
    if (!std::isfinite(v) || std::strtod(out.c_str(), nullptr) == v) break;
  }
  if (out.find_first_of(".eEn") == std::string::npos) out += ".0";
  return out;
}

namespace {

// The number in `text` if all of it is one (decimal or exponent form).
bool parse_number(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

std::string unquoted(const std::string& text) {
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') && text.back() == text.front())
    return text.substr(1, text.size() - 2);
  return text;
}

// "[6.54, 6.96]" or "6.54,6.96" as numbers; false when an element is not a number.
bool parse_number_list(const std::string& text, std::vector<Real>* values) {
  std::string body = text;
  const auto first = body.find_first_not_of(" \t");
  const auto last = body.find_last_not_of(" \t");
  body = first == std::string::npos ? std::string() : body.substr(first, last - first + 1);
  if (body.size() >= 2 && body.front() == '[' && body.back() == ']') body = body.substr(1, body.size() - 2);
  values->clear();
  if (body.find_first_not_of(" \t") == std::string::npos) return true;
  std::size_t start = 0;
  while (start <= body.size()) {
    const std::size_t comma = std::min(body.find(',', start), body.size());
    std::string element = body.substr(start, comma - start);
    const auto a = element.find_first_not_of(" \t");
    const auto b = element.find_last_not_of(" \t");
    element = a == std::string::npos ? std::string() : element.substr(a, b - a + 1);
    double v = 0.0;
    if (!parse_number(element, &v)) return false;
    values->push_back(v);
    start = comma + 1;
  }
  return true;
}

}  // namespace

template <class Target>
std::string Parameter<Target>::type_name() const {
  switch (type) {
    case ParameterType::number: return "number";
    case ParameterType::integer: return "integer";
    case ParameterType::text:
    case ParameterType::choice: return "string";
    case ParameterType::number_list: return "array of numbers";
  }
  return "?";
}

template <class Target>
std::string Parameter<Target>::allowed() const {
  std::ostringstream s;
  if (type == ParameterType::text) return "any string";
  if (type == ParameterType::choice) {
    s << "one of";
    for (std::size_t k = 0; k < choices.size(); ++k) s << (k ? ", " : " ") << '"' << choices[k] << '"';
    return s.str();
  }
  if (type == ParameterType::number_list) s << "an array of numbers, each ";
  s << "[" << minimum << ", " << maximum << "]";
  if (!unit.empty()) s << " " << unit;
  if (optional()) s << ", or unset (" << automatic << ")";
  return s.str();
}

template <class Target>
std::string Parameter<Target>::value_string(const Target& target) const {
  auto& t = const_cast<Target&>(target);
  switch (type) {
    case ParameterType::number: return optional() && is_automatic(number(t)) ? "" : format_number(number(t));
    case ParameterType::integer: return std::to_string(integer(t));
    case ParameterType::text: return quoted_string(text(t));
    case ParameterType::choice: {
      const int k = choice_index(target);
      return quoted_string(k >= 0 && k < static_cast<int>(choices.size()) ? choices[k] : "?");
    }
    case ParameterType::number_list: {
      std::string out = "[";
      for (std::size_t k = 0; k < numbers(t).size(); ++k) out += (k ? ", " : "") + format_number(numbers(t)[k]);
      return out + "]";
    }
  }
  return "";
}

template <class Target>
std::string Parameter<Target>::check(const Target& target) const {
  auto& t = const_cast<Target&>(target);
  std::ostringstream m;
  if (type == ParameterType::number) {
    const Real v = number(t);
    if (optional() && is_automatic(v)) return "";
    if (!std::isfinite(v) || v < minimum || v > maximum) m << "value " << v << " is outside the allowed range " << allowed();
  } else if (type == ParameterType::integer) {
    const int v = integer(t);
    if (v < minimum || v > maximum) m << "value " << v << " is outside the allowed range " << allowed();
  } else if (type == ParameterType::number_list) {
    for (const Real v : numbers(t))
      if (!std::isfinite(v) || v < minimum || v > maximum) {
        m << "element " << v << " is outside the allowed range " << allowed();
        break;
      }
  }
  return m.str();
}

template <class Target>
std::string Parameter<Target>::set_from_text(Target& target, const std::string& text_value) const {
  switch (type) {
    case ParameterType::number: {
      double v = 0.0;
      if (optional() && (text_value == "unset" || text_value == "\"unset\"")) {
        number(target) = automatic_value;
        return "";
      }
      if (!parse_number(text_value, &v)) return "\"" + text_value + "\" is not a number; allowed " + allowed();
      Target copy = target;
      number(copy) = v;
      const std::string problem = check(copy);
      if (!problem.empty()) return problem;
      number(target) = v;
      return "";
    }
    case ParameterType::integer: {
      double v = 0.0;
      if (!parse_number(text_value, &v) || v != std::floor(v) || std::abs(v) > 2e9)
        return "\"" + text_value + "\" is not an integer; allowed " + allowed();
      Target copy = target;
      integer(copy) = static_cast<int>(v);
      const std::string problem = check(copy);
      if (!problem.empty()) return problem;
      integer(target) = static_cast<int>(v);
      return "";
    }
    case ParameterType::text: text(target) = unquoted(text_value); return "";
    case ParameterType::choice: {
      const std::string value = unquoted(text_value);
      for (std::size_t k = 0; k < choices.size(); ++k)
        if (choices[k] == value) {
          set_choice_index(target, static_cast<int>(k));
          return "";
        }
      return "value \"" + value + "\" is not " + allowed();
    }
    case ParameterType::number_list: {
      std::vector<Real> values;
      if (!parse_number_list(text_value, &values))
        return "\"" + text_value + "\" is not a list of numbers (write 6.54,6.96 or [6.54, 6.96]); allowed " + allowed();
      Target copy = target;
      numbers(copy) = values;
      const std::string problem = check(copy);
      if (!problem.empty()) return problem;
      numbers(target) = values;
      return "";
    }
  }
  return "unknown parameter type";
}

template struct Parameter<CaseConfig>;
template struct Parameter<ProbeSpec>;

const ParameterSpec* find_parameter(const std::string& key) {
  for (const auto& p : parameter_table())
    if (p.key == key) return &p;
  return nullptr;
}

const ProbeParameterSpec* find_probe_parameter(const std::string& key) {
  for (const auto& p : probe_parameter_table())
    if (p.key == key) return &p;
  return nullptr;
}

std::string choice_name(const std::string& key, const CaseConfig& config) {
  const ParameterSpec* spec = find_parameter(key);
  if (!spec || spec->type != ParameterType::choice) return "?";
  const int k = spec->choice_index(config);
  return k >= 0 && k < static_cast<int>(spec->choices.size()) ? spec->choices[k] : "?";
}

std::string probe_kind_name(ProbeKind kind) {
  ProbeSpec probe;
  probe.kind = kind;
  const ProbeParameterSpec* spec = find_probe_parameter("kind");
  return spec->choices[spec->choice_index(probe)];
}

void apply_overrides(CaseConfig& config, const std::vector<std::string>& assignments, const std::string& source) {
  std::string errors;
  for (const std::string& assignment : assignments) {
    const std::size_t equals = assignment.find('=');
    const std::string key = assignment.substr(0, equals);
    const ParameterSpec* spec = find_parameter(key);
    std::string problem;
    if (equals == std::string::npos)
      problem = "'" + assignment + "' is not KEY=VALUE (for example sph.dp_m=0.01)";
    else if (!spec) {
      std::string known;
      const std::string section = key.substr(0, key.find('.'));
      for (const auto& p : parameter_table())
        if (p.section() == section) known += (known.empty() ? "" : ", ") + p.key;
      problem = "unknown key '" + key + "'" + (known.empty() ? " (keys are written section.name, e.g. sph.dp_m)"
                                                              : " (keys of [" + section + "]: " + known + ")");
    } else {
      const std::string value = assignment.substr(equals + 1);
      const std::string message = spec->set_from_text(config, value);
      if (!message.empty()) problem = "key '" + key + "': " + message;
    }
    if (!problem.empty()) errors += (errors.empty() ? "" : "\n") + source + ": " + problem;
  }
  if (!errors.empty()) throw PresetError(errors);
}

}  // namespace flumelab
