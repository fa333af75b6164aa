#include "yaml_view.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "ntrailer/error.hpp"

namespace ntrailer {
namespace {

std::string position(const YAML::Mark& m) {
  return std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void reject_duplicates(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (n.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.Scalar();
      const std::string sub = path.empty() ? key : path + "." + key;
      if (auto s = seen.find(key); s != seen.end())
        throw InputError(file + ":" + position(it->first.Mark()) + ": " + sub + ": duplicate key (first at line " +
                         std::to_string(s->second.line + 1) + ")");
      seen.emplace(key, it->first.Mark());
      reject_duplicates(it->second, file, sub);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) reject_duplicates(n[i], file, path + "." + std::to_string(i));
  }
}

bool is_index(const std::string& s) {
  return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

YAML::Node load_yaml(const std::string& file, const std::vector<std::string>& overrides, YamlSource& source) {
  source.file = file;
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the config file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + position(e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file + ": the config must be a YAML map");
  reject_duplicates(root, file, "");
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set " + o + ": expected KEY.PATH=VALUE");
    const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw InputError("--set " + o + ": the value is not valid YAML: " + e.msg);
    }
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string p; std::getline(ss, p, '.');) {
      if (p.empty()) throw InputError("--set " + o + ": empty key in path");
      parts.push_back(p);
    }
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
        if (!next.IsMap() && !next.IsSequence())
          throw InputError("--set " + o + ": " + walked + " is a scalar, it has no key '" + parts[i + 1] + "'");
      }
      cur.reset(next);
    }
    if (cur.IsSequence()) {
      if (!is_index(parts.back()) || std::stoul(parts.back()) >= cur.size())
        throw InputError("--set " + o + ": " + key + " is not an index of the list");
      cur[std::stoul(parts.back())] = value;
    } else {
      cur[parts.back()] = value;
    }
    source.overridden.insert(key);
  }
  return root;
}

std::string YamlView::where() const {
  for (const std::string& o : src_->overridden)
    if (path_ == o || path_.rfind(o + ".", 0) == 0) return "--set " + o + ": " + path_;
  const YAML::Mark m = node_.Mark();
  if (m.line < 0) return src_->file + ": " + path_;
  return src_->file + ":" + position(m) + ": " + path_;
}

void YamlView::fail(const std::string& message) const { throw InputError(where() + ": " + message); }

void YamlView::expect_map(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map");
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string msg = "unknown key '" + key + "'; allowed:";
      for (const char* a : allowed) msg += std::string(" ") + a;
      YamlView(it->first, path_.empty() ? key : path_ + "." + key, src_).fail(msg);
    }
  }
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
  const std::string s = node_.Scalar();
  if (node_.Tag() != "!") {  // plain (unquoted) scalar
    try {
      std::size_t pos = 0;
      const double v = std::stod(s, &pos);
      if (pos == s.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    // a·pi/b expressions for angles
    static const std::regex expr(R"(^\s*([+-]?)\s*(?:([0-9.eE+-]+)\s*\*\s*)?pi\s*(?:/\s*([0-9.eE+-]+))?\s*$)");
    std::smatch m;
    if (std::regex_match(s, m, expr)) {
      try {
        auto whole = [](const std::string& t) {
          std::size_t pos = 0;
          const double x = std::stod(t, &pos);
          if (pos != t.size()) throw std::invalid_argument(t);
          return x;
        };
        double v = std::numbers::pi;
        if (m[2].matched) v *= whole(m[2].str());
        if (m[3].matched) v /= whole(m[3].str());
        if (m[1].str() == "-") v = -v;
        if (std::isfinite(v)) return v;
      } catch (const std::exception&) {
      }
    }
  }
  fail("expected a finite number, got '" + s + "'");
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
  const std::string s = node_.Scalar();
  try {
    std::size_t pos = 0;
    const long v = std::stol(s, &pos);
    if (pos == s.size()) return v;
  } catch (const std::exception&) {
  }
  fail("expected an integer, got '" + s + "'");
}

bool YamlView::boolean() const {
  if (node_.IsScalar() && node_.Tag() != "!") {
    const std::string s = node_.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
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
