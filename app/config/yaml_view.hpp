// Strict, located reading of YAML: every value is read through a YamlView that knows its key path
// and its file position, so any error says "file:line:col: key.path: what is wrong". Maps reject
// unknown keys (listing the allowed ones); keys that are not strings, duplicate keys, anchors and
// aliases are rejected at load.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ntrailer {

struct YamlSource {
  std::string file;
  std::set<std::string> overridden;  // key paths set by --set
};

/// Parses `file`, rejects duplicate keys, applies KEY.PATH=VALUE overrides.
YAML::Node load_yaml(const std::string& file, const std::vector<std::string>& overrides, YamlSource& source);

class YamlView {
 public:
  YamlView(YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source)
      : node_(std::move(node)), path_(std::move(path)), src_(std::move(source)) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  std::string where() const;
  [[noreturn]] void fail(const std::string& message) const;

  /// This node must be a map whose keys are among `allowed`.
  void expect_map(std::initializer_list<const char*> allowed) const;
  void expect_map(const std::vector<std::string>& allowed) const;
  /// The entries of this map in file order (each key a string: checked).
  std::vector<std::pair<std::string, YamlView>> entries() const;
  bool has(const char* key) const { return node_.IsMap() && node_[key]; }
  YamlView at(const char* key) const;                 // required key
  std::optional<YamlView> maybe(const char* key) const;
  std::size_t size() const;                           // sequence length
  YamlView item(std::size_t i) const;

  double real() const;  // a number, or an expression like "pi/2", "-3*pi/4"
  double real_positive() const;
  double real_nonnegative() const;
  long integer() const;
  bool boolean() const;
  std::string text() const;
  std::string choice(std::initializer_list<const char*> allowed) const;
  std::vector<double> reals(std::size_t expected) const;  // expected == 0: any length ≥ 1
  std::vector<std::string> texts() const;

 private:
  YAML::Node key_node(const std::string& key) const;  // the key's own node (its position)
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const YamlSource> src_;
};

}  // namespace ntrailer
