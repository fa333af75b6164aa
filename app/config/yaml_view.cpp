#include "yaml_view.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "ntrailer/error.hpp"
#include "ntrailer/parameters.hpp"

namespace ntrailer {
namespace {

std::string position(const YAML::Mark& m) {
  return std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

/// Refuses anchors and aliases while only reading the event stream (linear time), before
/// YAML::Load builds nodes that later walks would expand (a 10-level alias bomb: ~35 min).
class NoAliases : public YAML::EventHandler {
 public:
  explicit NoAliases(std::string where) : where_(std::move(where)) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { check(m, a); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { refuse(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a, const std::string&) override { check(m, a); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    check(m, a);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    check(m, a);
  }
  void OnMapEnd() override {}
  void OnAnchor(const YAML::Mark& m, const std::string&) override { refuse(m); }

 private:
  void check(const YAML::Mark& m, YAML::anchor_t a) const {
    if (a != YAML::NullAnchor) refuse(m);
  }
  [[noreturn]] void refuse(const YAML::Mark& m) const {
    throw InputError(where_ + ":" + position(m) + ": YAML anchors (&) and aliases (*) are not accepted");
  }
  std::string where_;
};

/// `text` as YAML; errors name `where` (a file, or "--set KEY=VALUE").
YAML::Node parse(const std::string& text, const std::string& where) {
  try {
    if (text.find_first_of("&*") != std::string::npos) {  // without '&' or '*' there is no anchor or alias
      std::istringstream events(text);
      YAML::Parser parser(events);
      NoAliases handler(where);
      parser.HandleNextDocument(handler);
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(where + ":" + position(e.mark) + ": YAML syntax error: " + e.msg);
  }
}

/// Every map key a string (a non-null scalar), none twice, at any depth. `where` locates a mark.
void check_keys(const YAML::Node& n, const std::function<std::string(const YAML::Mark&)>& where, const std::string& path) {
  if (n.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar())
        throw InputError(where(it->first.Mark()) + ": " + (path.empty() ? "(top level)" : path) + ": keys must be strings");
      const std::string key = it->first.Scalar();
      const std::string sub = path.empty() ? key : path + "." + key;
      if (auto s = seen.find(key); s != seen.end())
        throw InputError(where(it->first.Mark()) + ": " + sub + ": duplicate key (first at line " +
                         std::to_string(s->second.line + 1) + ")");
      seen.emplace(key, it->first.Mark());
      check_keys(it->second, where, sub);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) check_keys(n[i], where, path + "." + std::to_string(i));
  }
}

bool is_index(const std::string& s) {
  return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

std::string read_text(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file + ": cannot open the config file: it is a directory");
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the config file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file + ": cannot read the config file");
  return text.str();
}

/// One KEY.PATH=VALUE, checked and its value parsed.
struct Override {
  std::string key;
  std::vector<std::string> parts;
  YAML::Node value;
};

/// True when `t` is a decimal number, [+-]? (D+ (. D*)? | . D+) ([eE] [+-]? D+)?, which YAML reads
/// as a plain scalar of the same text (no indicator, space or marker like "---" in it).
bool plain_number(std::string_view t) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i - from;
  };
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < t.size() && t[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

/// `plain_numbers`: a value that is a plain decimal number becomes its scalar node without a YAML
/// parse (what YAML::Load makes of it: the same text, tag "?"; a sweep's swept values, whose parse
/// was 3 % of a sweep of short runs). Only its text and tag are used then, not its mark.
Override parse_override(const std::string& o, bool plain_numbers = false) {
  const auto eq = o.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set " + o + ": expected KEY.PATH=VALUE");
  Override r{o.substr(0, eq), {}, {}};
  const std::string text = o.substr(eq + 1);
  std::stringstream ss(r.key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw InputError("--set " + o + ": empty key in path");
    r.parts.push_back(p);
  }
  if (r.key.back() == '.') throw InputError("--set " + o + ": empty key in path");
  if (plain_numbers && plain_number(text)) {
    r.value = YAML::Node(text);
    r.value.SetTag("?");
    return r;
  }
  r.value = parse(text, "--set " + o);
  check_keys(r.value, [&](const YAML::Mark&) { return "--set " + r.key; }, r.key);
  return r;
}

/// Applies one KEY.PATH=VALUE to `root`; returns KEY.PATH.
std::string apply_override(YAML::Node& root, const std::string& o) {
  const Override ov = parse_override(o);
  const std::vector<std::string>& parts = ov.parts;
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked += (i ? "." : "") + parts[i];
    YAML::Node next;
    if (cur.IsSequence()) {
      if (!is_index(parts[i]) || std::stoul(parts[i]) >= cur.size())
        throw InputError("--set " + o + ": " + walked + " is not an index of the list");
      next.reset(cur[std::stoul(parts[i])]);
    } else {
      if (!cur[parts[i]]) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[parts[i]]);
    }
    if (!next.IsMap() && !next.IsSequence())
      throw InputError("--set " + o + ": " + walked + " is a scalar, it has no key '" + parts[i + 1] + "'");
    cur.reset(next);
  }
  if (cur.IsSequence()) {
    if (!is_index(parts.back()) || std::stoul(parts.back()) >= cur.size())
      throw InputError("--set " + o + ": " + ov.key + " is not an index of the list");
    cur[std::stoul(parts.back())] = ov.value;
  } else {
    cur[parts.back()] = ov.value;
  }
  return ov.key;
}

/// The scalar an override replaces, if the whole path exists and ends at a scalar (found without
/// creating anything); else an undefined node.
YAML::Node existing_scalar(const YAML::Node& root, const std::vector<std::string>& parts) {
  YAML::Node cur = root;
  for (const std::string& p : parts) {
    const YAML::Node& at = cur;  // const: a missing key gives an invalid node instead of a new entry
    const YAML::Node next = cur.IsSequence() && is_index(p) && std::stoul(p) < cur.size() ? at[std::stoul(p)]
                            : cur.IsMap()                                               ? at[p]
                                                                                        : YAML::Node(YAML::NodeType::Undefined);
    if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    cur.reset(next);
  }
  return cur.IsScalar() ? cur : YAML::Node(YAML::NodeType::Undefined);
}

/// Where an override adds a scalar under keys that are missing: the map that gets the first new
/// key, and that key's depth in `parts`; nullopt unless every existing step is a map or a valid list
/// index and the last key is missing from its map (found without creating anything).
std::optional<std::pair<YAML::Node, std::size_t>> missing_key(const YAML::Node& root, const std::vector<std::string>& parts) {
  YAML::Node cur = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const YAML::Node& at = cur;
    if (cur.IsSequence() && i + 1 < parts.size() && is_index(parts[i]) && std::stoul(parts[i]) < cur.size()) {
      cur.reset(at[std::stoul(parts[i])]);
      continue;
    }
    if (!cur.IsMap()) return std::nullopt;
    const YAML::Node next = at[parts[i]];
    if (!next.IsDefined()) return std::make_pair(cur, i);
    if (i + 1 == parts.size() || (!next.IsMap() && !next.IsSequence())) return std::nullopt;
    cur.reset(next);
  }
  return std::nullopt;
}

}  // namespace

namespace {
std::atomic<std::uint64_t> parsed_count{0};  // ParsedYaml objects made so far: their ids
}  // namespace

ParsedYaml::ParsedYaml(const std::string& file)
    : file_(file), text_(read_text(file)), root_(parse(text_, file)), id_(++parsed_count) {
  if (!root_.IsMap()) throw InputError(file + ": the config must be a YAML map");
  check_keys(root_, [&](const YAML::Mark& m) { return file + ":" + position(m); }, "");
}

ParsedYaml::Overridden::Overridden(const ParsedYaml& base, const std::vector<std::string>& overrides, YamlSource& source)
    : root_(base.root_) {
  source.file = base.file_;
  for (const std::string& o : overrides) {  // in order, as load_yaml: the first bad one is reported
    const Override ov = parse_override(o, true);
    YAML::Node target = existing_scalar(root_, ov.parts);
    const auto missing = ov.value.IsScalar() && !target.IsDefined() ? missing_key(root_, ov.parts) : std::nullopt;
    if (!ov.value.IsScalar() || (!target.IsDefined() && !missing)) {  // a map, a list, null: a tree of its own
      restore();
      root_.reset(parse(base.text_, base.file_));  // reset, not =: assigning would overwrite the parsed tree
      for (const std::string& o : overrides) source.overridden.insert(apply_override(root_, o));
      return;
    }
    if (missing) {  // new keys, as apply_override adds them; removed at the end
      auto [map, depth] = *missing;
      saved_.push_back({map, "", "", ov.parts[depth]});
      for (std::size_t i = depth; i + 1 < ov.parts.size(); ++i) {
        map[ov.parts[i]] = YAML::Node(YAML::NodeType::Map);
        map.reset(map[ov.parts[i]]);
      }
      target.reset(map[ov.parts.back()]);
      ++base.added_;
    } else {
      saved_.push_back({target, target.Scalar(), target.Tag(), ""});
    }
    target = ov.value.Scalar();  // std::string assignment: in place, the node (and its position) kept
    target.SetTag(ov.value.Tag());
    source.overridden.insert(ov.key);
  }
}

void ParsedYaml::Overridden::restore() {
  for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) {
    if (!it->added.empty()) {
      it->node.remove(it->added);
      continue;
    }
    it->node = it->scalar;
    it->node.SetTag(it->tag);
  }
  saved_.clear();
}

YAML::Node load_yaml(const std::string& file, const std::vector<std::string>& overrides, YamlSource& source) {
  source.file = file;
  YAML::Node root = parse(read_text(file), file);
  if (!root.IsMap()) throw InputError(file + ": the config must be a YAML map");
  check_keys(root, [&](const YAML::Mark& m) { return file + ":" + position(m); }, "");
  for (const std::string& o : overrides) source.overridden.insert(apply_override(root, o));
  return root;
}

std::string YamlView::where() const {
  for (const std::string& o : src_->overridden)
    if (path_ == o || path_.rfind(o + ".", 0) == 0) return "--set " + o + ": " + path_;
  const YAML::Mark m = node_.Mark();
  if (m.line < 0)  // a map that --set created on its way to a deeper key
    for (const std::string& o : src_->overridden)
      if (o.rfind(path_ + ".", 0) == 0) return "--set " + o + ": " + path_;
  const std::string at = m.line < 0 ? src_->file : src_->file + ":" + position(m);
  return path_.empty() ? at : at + ": " + path_;  // the top level has no key path
}

void YamlView::fail(const std::string& message) const { throw InputError(where() + ": " + message); }

void YamlView::expect_map(std::initializer_list<const char*> allowed) const {
  expect_map(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlView::expect_map(const std::vector<std::string>& allowed) const {
  for (const auto& [key, value] : entries()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string msg = "unknown key '" + key + "'; allowed:";
    for (const std::string& a : allowed) msg += " " + a;
    YamlView(key_node(key), value.path(), src_).fail(msg);
  }
}

std::vector<std::pair<std::string, YamlView>> YamlView::entries() const {
  if (!node_.IsMap()) fail("expected a map");
  std::vector<std::pair<std::string, YamlView>> v;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) YamlView(it->first, path_, src_).fail("keys must be strings");
    const std::string key = it->first.Scalar();
    v.emplace_back(key, YamlView(it->second, path_.empty() ? key : path_ + "." + key, src_));
  }
  return v;
}

YAML::Node YamlView::key_node(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->first;
  return YAML::Node();
}

YamlView YamlView::at(const char* key) const {
  auto v = maybe(key);
  if (!v) fail(std::string("missing required key '") + key + "'");
  return *v;
}

std::optional<YamlView> YamlView::maybe(const char* key) const {
  if (!node_.IsMap()) fail("expected a map");
  YAML::Node n = node_[key];
  if (!n) return std::nullopt;
  return YamlView(n, path_.empty() ? key : path_ + "." + key, src_);
}

std::size_t YamlView::size() const {
  if (!node_.IsSequence()) fail("expected a list");
  return node_.size();
}

YamlView YamlView::item(std::size_t i) const { return YamlView(node_[i], path_ + "." + std::to_string(i), src_); }

double YamlView::real() const {
  if (!node_.IsScalar()) fail("expected a number");
  if (node_.Tag() != "!")  // plain (unquoted) scalar
    if (const auto v = parse_real(node_.Scalar())) return *v;
  fail("expected a finite number, got '" + node_.Scalar() + "'");
}

double YamlView::real_positive() const {
  const double v = real();
  if (!(v > 0.0)) fail("must be > 0, got " + node_.Scalar());
  return v;
}

double YamlView::real_nonnegative() const {
  const double v = real();
  if (!(v >= 0.0)) fail("must be >= 0, got " + node_.Scalar());
  return v;
}

long YamlView::integer() const {
  if (!node_.IsScalar() || node_.Tag() == "!") fail("expected an integer");
  if (const auto v = parse_integer(node_.Scalar())) return *v;
  fail("expected an integer, got '" + node_.Scalar() + "'");
}

bool YamlView::boolean() const {
  if (node_.IsScalar() && node_.Tag() != "!")
    if (const auto v = parse_boolean(node_.Scalar())) return *v;
  fail("expected true or false");
}

std::string YamlView::text() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::string YamlView::choice(std::initializer_list<const char*> allowed) const {
  const std::string s = text();
  std::string list;
  for (const char* a : allowed) {
    if (s == a) return s;
    list += std::string(" '") + a + "'";
  }
  fail("'" + s + "' is not one of" + list);
}

std::vector<double> YamlView::reals(std::size_t expected) const {
  if (!node_.IsSequence()) fail("expected a list of numbers");
  if (expected && node_.size() != expected)
    fail("expected " + std::to_string(expected) + " entries (one per trailer), got " + std::to_string(node_.size()));
  if (node_.size() == 0) fail("expected a non-empty list");
  std::vector<double> v;
  for (std::size_t i = 0; i < node_.size(); ++i) v.push_back(item(i).real());
  return v;
}

std::vector<std::string> YamlView::texts() const {
  if (!node_.IsSequence()) fail("expected a list of strings");
  std::vector<std::string> v;
  for (std::size_t i = 0; i < node_.size(); ++i) v.push_back(item(i).text());
  return v;
}

}  // namespace ntrailer
