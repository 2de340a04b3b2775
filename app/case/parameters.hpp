// The parameter table: every preset key declared once with its label, unit, range and meaning.
// Preset loading, `--set KEY=VALUE`, the preset-as-run writer, validation messages and GUI panels
// walk this table. Choices are string enums in files and enums in CaseConfig.
#pragma once
#include "app/case/case_config.hpp"

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace flumelab {

// Bad input (exit code 2): the message names the file (or "--set") and the key.
class PresetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// number_list: a TOML array of numbers, each in [minimum, maximum] (e.g. picture times).
enum class ParameterType { number, integer, text, choice, number_list };

// One key of a table whose values live in a Target (CaseConfig for sections, ProbeSpec for [[probe]]).
template <class Target>
struct Parameter {
  std::string key;          // "section.name" as written in preset files ("name" for probe keys)
  std::string label;        // short human label
  std::string unit;         // SI unit, "" when dimensionless
  ParameterType type = ParameterType::number;
  Real minimum = 0.0;       // inclusive numeric range (numbers and integers)
  Real maximum = 0.0;
  std::vector<std::string> choices;  // the allowed strings of a choice
  // Numbers that may be left unset (NaN in the config): what the value is then, e.g. "B / 2".
  // Empty: the key always has a value.
  std::string automatic;
  std::string description;
  std::function<Real&(Target&)> number;
  std::function<int&(Target&)> integer;
  std::function<std::string&(Target&)> text;
  std::function<std::vector<Real>&(Target&)> numbers;  // number_list
  std::function<int(const Target&)> choice_index;       // position of the value in `choices`
  std::function<void(Target&, int)> set_choice_index;

  std::string section() const { return key.substr(0, key.find('.')); }
  std::string name() const { return key.substr(key.find('.') + 1); }
  std::string type_name() const;    // "number", "integer", "string", "array of numbers"
  std::string allowed() const;      // "[a, b] m" or "one of \"a\", \"b\""
  bool optional() const { return !automatic.empty(); }
  // The value as a TOML literal ("" for an unset optional number).
  std::string value_string(const Target& target) const;
  // The value's problem, or "" when it is in range / one of the choices.
  std::string check(const Target& target) const;
  // Sets the value from text as written after `--set key=`: a number, an integer, or a string with
  // or without quotes; "unset" for an optional number; numbers separated by commas (with or without
  // brackets) for a list, "[]" for an empty one. Returns "" or a sentence naming what is wrong
  // (the value is then unchanged).
  std::string set_from_text(Target& target, const std::string& text) const;
};

using ParameterSpec = Parameter<CaseConfig>;
using ProbeParameterSpec = Parameter<ProbeSpec>;

const std::vector<ParameterSpec>& parameter_table();
const ParameterSpec* find_parameter(const std::string& key);
const std::vector<ProbeParameterSpec>& probe_parameter_table();
const ProbeParameterSpec* find_probe_parameter(const std::string& key);

// The name of an enum value in its key's choices (for messages and titles), e.g.
// choice_name("structure.type", config) == "double-perforated-caisson".
std::string choice_name(const std::string& key, const CaseConfig& config);
std::string probe_kind_name(ProbeKind kind);

// One problem found in a config: the key and a sentence naming the allowed range.
// Particles a config will have, estimated before anything is built (the memory check), and the
// bytes each needs in a run (406 measured on the bench flume, with margin for the outputs).
double estimated_particles(const CaseConfig& config);
constexpr double estimated_bytes_per_particle = 600.0;

struct ConfigProblem {
  std::string key;
  std::string message;
};

// Range and consistency checks of a whole config (empty when valid): every key against the table,
// then the geometry (the structure realised on the particle lattice), the waves and the probes.
std::vector<ConfigProblem> validate_config(const CaseConfig& config);

// Problems that are worth a warning but do not stop a run (coarse resolution, for instance).
std::vector<ConfigProblem> config_warnings(const CaseConfig& config);

// A number as written in presets and messages (shortest round-trip form).
std::string format_number(Real value);

// Applies `KEY=VALUE` overrides (from --set) through the parameter table. Throws PresetError (exit
// 2) naming `source` ("--set"), the key and the allowed range, as a preset would.
void apply_overrides(CaseConfig& config, const std::vector<std::string>& assignments, const std::string& source);

}  // namespace flumelab
