// Declared, typed, validated plugin parameters (in the spirit of generate_parameter_library):
// a plugin lists ParameterSpecs; the core validates user values against them before the plugin
// is constructed, fills defaults, and reports the resolved values back.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ntrailer {

enum class ParameterType { Real, Integer, Boolean, Text, Table };
const char* to_string(ParameterType t);

/// A table parameter's value: rows of reals of one width (a list of points, a polyline), row-major.
struct ParameterTable {
  std::size_t columns = 0;
  std::vector<double> values;
  std::size_t rows() const { return columns ? values.size() / columns : 0; }
  double operator()(std::size_t row, std::size_t column) const { return values[row * columns + column]; }
  bool operator==(const ParameterTable&) const = default;
};

using ParameterValue = std::variant<double, long, bool, std::string, ParameterTable>;
std::string to_string(const ParameterValue& v);

struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::Real;
  std::optional<ParameterValue> default_value;  // none: the user must give it
  std::optional<double> min, max;               // bounds for Real / Integer
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;             // allowed values for Text
  std::size_t min_columns = 0, columns = 0;     // Table: the row width, from min_columns to columns
  std::string description;
  std::string unit;

  // Fluent helpers so a plugin declares a parameter in one line.
  static ParameterSpec real(std::string name, double def, std::string description, std::string unit = "");
  static ParameterSpec integer(std::string name, long def, std::string description);
  static ParameterSpec boolean(std::string name, bool def, std::string description);
  static ParameterSpec text(std::string name, std::string def, std::vector<std::string> choices,
                            std::string description);
  /// A table of rows of `columns` reals (given in YAML as a list of lists); `optional_columns` of
  /// them may be left off the end of every row. Default: no rows.
  static ParameterSpec table(std::string name, std::size_t columns, std::string description, std::string unit = "",
                             std::size_t optional_columns = 0);
  ParameterSpec& positive() { min = 0.0; min_exclusive = true; return *this; }
  ParameterSpec& at_least(double v) { min = v; min_exclusive = false; return *this; }
  ParameterSpec& at_most(double v) { max = v; max_exclusive = false; return *this; }
  ParameterSpec& below(double v) { max = v; max_exclusive = true; return *this; }

  /// "k_a: real > 0, default 2 — orienting gain" (for `ntrailer plugins` and docs).
  std::string describe() const;
  /// Empty if `v` satisfies type and bounds, else the reason (e.g. "must be > 0").
  std::string violation(const ParameterValue& v) const;
};

/// The number syntax of configs and command lines: a plain decimal that std::stod reads completely
/// and that is finite (`1`, `-0.2`, `1e-7`), or an angle expression [±][a*]pi[/b] (`pi/2`,
/// `-3*pi/4`). nullopt for anything else (`inf`, `nan`, `pi/2+0.05`).
std::optional<double> parse_real(std::string_view text);
/// A decimal integer read completely that fits a long; nullopt otherwise (`1.5`, `9.2e18`).
std::optional<long> parse_integer(std::string_view text);
/// true/True/TRUE or false/False/FALSE; nullopt otherwise (`yes`, `on`).
std::optional<bool> parse_boolean(std::string_view text);

/// A table's value from rows read elsewhere (a YAML list of lists): empty if the rows fit `spec`
/// (all of one width within its columns), else the reason naming the row ("row 3 has 1 entries"),
/// whose index goes to `bad_row`.
std::string table_from_rows(const ParameterSpec& spec, const std::vector<std::vector<double>>& rows,
                            ParameterTable& out, std::size_t* bad_row = nullptr);

/// The one parser and check of a plugin parameter given as text (a config file, --set, the
/// conformance suites' --param): the value of `text` typed by `spec` (an integer is accepted where a
/// real is declared; a real also as a `pi` expression), checked against its type, bounds and
/// choices. `quoted`: the text was a quoted YAML scalar, which is always a string. Throws
/// std::invalid_argument with the reason, e.g. "must be > 0, got -1 (T_F: real > 0, default 0.05 [s]
/// — filter time constant T_F)".
ParameterValue parse_parameter(const ParameterSpec& spec, std::string_view text, bool quoted = false);

/// Validated values, one per declared parameter.
class ParameterValues {
 public:
  ParameterValues() = default;
  explicit ParameterValues(std::map<std::string, ParameterValue> v) : v_(std::move(v)) {}
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const ParameterTable& table(const std::string& name) const;
  const std::map<std::string, ParameterValue>& all() const { return v_; }
  void set(const std::string& name, ParameterValue v) { v_[name] = std::move(v); }

 private:
  const ParameterValue& at(const std::string& name) const;
  std::map<std::string, ParameterValue> v_;
};

/// Fills defaults and checks types/bounds/unknown names; throws InputError naming `where`.
ParameterValues resolve_parameters(const std::vector<ParameterSpec>& specs,
                                   const std::map<std::string, ParameterValue>& given,
                                   const std::string& where);

}  // namespace ntrailer
