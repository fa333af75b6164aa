// Strict, located reading of YAML: every value is read through a YamlView that knows its key path
// and its file position, so any error says "file:line:col: key.path: what is wrong". Maps reject
// unknown keys (listing the allowed ones); keys that are not strings, duplicate keys, anchors and
// aliases are rejected at load.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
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

/// A config file read and parsed once (anchors refused, keys checked, as load_yaml does), for
/// loading it many times with different overrides: a sweep's worker parses its base once
/// (docs/performance.md, "Sweep overhead").
class ParsedYaml {
 public:
  explicit ParsedYaml(const std::string& file);  // throws InputError as load_yaml does
  const std::string& file() const { return file_; }
  /// Keys added in place so far: their nodes stay in the tree's memory until it is freed, so a
  /// long-lived user parses the file anew after many (a sweep's worker: every 10,000).
  std::size_t added() const { return added_; }
  /// Unique to this object among all ParsedYaml of the process (a ReadCache knows its base by it).
  std::uint64_t id() const { return id_; }

  /// The tree with KEY.PATH=VALUE overrides applied, while this object lives. An override by a
  /// scalar of an existing scalar, or of keys that are missing, is written into the parsed tree in
  /// place and undone at the end (a ParsedYaml serves one Overridden at a time); any other override
  /// gets a fresh parse of the text. Either way the tree's values and `source` are those load_yaml
  /// gives (positions differ only below overridden keys, which errors name as "--set KEY").
  class Overridden {
   public:
    Overridden(const ParsedYaml& base, const std::vector<std::string>& overrides, YamlSource& source);
    ~Overridden() { restore(); }
    Overridden(const Overridden&) = delete;
    Overridden& operator=(const Overridden&) = delete;
    const YAML::Node& root() const { return root_; }

   private:
    struct Saved {
      YAML::Node node;            // the scalar replaced, or the map a key was added to
      std::string scalar, tag;    // its former text and tag
      std::string added;          // the key added to `node` ("" for a replaced scalar)
    };
    void restore();
    YAML::Node root_;
    std::vector<Saved> saved_;  // the replaced scalars, in order
  };

 private:
  std::string file_, text_;
  YAML::Node root_;
  mutable std::size_t added_ = 0;
  std::uint64_t id_;
};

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
