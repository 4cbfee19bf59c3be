#include "overtake/io/yaml_reader.hpp"

#include "overtake/base/input_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace overtake::io {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_inclusive ? v < min : v <= min) return false;
  if (max_inclusive ? v > max : v >= max) return false;
  return true;
}

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << v;
  return s.str();
}
// The effective configuration keeps 12 significant digits: 1.225, not 1.2250000000000001.
YAML::Node number_node(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return YAML::Node(std::string(buf));
}

std::string Range::describe() const {
  const bool lo = std::isfinite(min);
  const bool hi = std::isfinite(max);
  if (!lo && !hi) return "a finite number";
  if (lo && !hi) return std::string("a finite number ") + (min_inclusive ? ">= " : "> ") + number_text(min);
  if (!lo && hi) return std::string("a finite number ") + (max_inclusive ? "<= " : "< ") + number_text(max);
  return std::string("a finite number in ") + (min_inclusive ? "[" : "(") + number_text(min) + ", " +
         number_text(max) + (max_inclusive ? "]" : ")");
}

// --- YamlDocument ----------------------------------------------------------------------------

namespace {

// yaml-cpp keeps both entries of a key given twice in one mapping and answers with the first: a
// silent choice between two values. Refused, naming both lines.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (node.IsMap()) {
    std::map<std::string, int> lines;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string key = it->first.Scalar();
      const int line = it->first.Mark().line + 1;
      const std::string where = path.empty() ? key : path + "." + key;
      if (const auto [at, inserted] = lines.emplace(key, line); !inserted)
        throw base::InputError(file, where, "the key is given twice (lines " + std::to_string(at->second) + " and " + std::to_string(line) +
                                                "): keep one");
      refuse_duplicate_keys(it->second, where, file);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) refuse_duplicate_keys(node[i], path + "[" + std::to_string(i) + "]", file);
  }
}

}  // namespace

YamlDocument::YamlDocument(YAML::Node node, std::string name, std::filesystem::path directory)
    : node_(std::move(node)), name_(std::move(name)), directory_(std::move(directory)) {}

YamlDocument YamlDocument::load(const std::filesystem::path& path) {
  auto doc = from_string(base::read_input_file(path, "YAML file"), path.string());
  doc.directory_ = path.parent_path();
  return doc;
}

YamlDocument YamlDocument::from_string(const std::string& text, std::string display_name) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw base::InputError(display_name, "", "not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!node.IsMap()) throw base::InputError(display_name, "", "expected a mapping of keys at the top level");
  refuse_duplicate_keys(node, "", display_name);
  YamlDocument doc(node, std::move(display_name), std::filesystem::path("."));
  doc.text_ = text;
  return doc;
}

YAML::Node YamlDocument::fresh_copy() const { return text_.empty() ? YAML::Clone(node_) : YAML::Load(text_); }

YamlDocument YamlDocument::from_node(YAML::Node node, std::string display_name, std::filesystem::path directory) {
  if (!node.IsMap()) throw base::InputError(display_name, "", "expected a mapping of keys at the top level");
  return YamlDocument(std::move(node), std::move(display_name), std::move(directory));
}

Section YamlDocument::root() { return Section(node_, name_, "", directory_, YAML::Node(YAML::NodeType::Map)); }

// --- Section ---------------------------------------------------------------------------------

Section::Section(YAML::Node node, std::string file, std::string path, std::filesystem::path directory,
                 YAML::Node effective)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      directory_(std::move(directory)),
      effective_(std::move(effective)) {}

bool Section::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }

std::string Section::key_path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

void Section::fail(const std::string& key, const std::string& message) const {
  std::string where = key_path(key);
  YAML::Node at = (!key.empty() && node_.IsMap() && node_[key].IsDefined()) ? node_[key] : node_;
  const YAML::Mark mark = at.Mark();
  // Nodes made in code (overrides, clones) carry no real mark; a value never sits at position 0.
  if (mark.line >= 0 && mark.pos > 0)
    where += " (line " + std::to_string(mark.line + 1) + ")";
  throw base::InputError(file_, where, message);
}

YAML::Node Section::lookup(const std::string& key, bool required) {
  read_.insert(key);
  if (!has(key)) {
    if (required) fail(key, "missing required key");
    return YAML::Node();
  }
  return node_[key];
}

std::string Section::read_scalar_text(const std::string& key) {
  YAML::Node n = lookup(key, true);
  if (!n.IsScalar()) fail(key, "expected a single value, got a " + std::string(n.IsSequence() ? "list" : "mapping"));
  return n.Scalar();
}

std::string Section::current_text(const std::string& key, const std::string& fallback) const {
  if (node_.IsMap() && node_[key].IsDefined() && node_[key].IsScalar()) return node_[key].Scalar();
  return fallback;
}

namespace {
bool parse_double(const std::string& text, double& out) {
  // YAML spellings of special floats are accepted so that they can be refused with a clear message.
  if (text == ".nan" || text == ".NaN" || text == ".NAN" || text == "nan" || text == "NaN") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (text == ".inf" || text == ".Inf" || text == "+.inf" || text == "inf") {
    out = std::numeric_limits<double>::infinity();
    return true;
  }
  if (text == "-.inf" || text == "-.Inf" || text == "-inf") {
    out = -std::numeric_limits<double>::infinity();
    return true;
  }
  try {
    std::size_t used = 0;
    out = std::stod(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}
}  // namespace

void Section::required(const std::string& key, double& out, Range range) {
  const std::string text = read_scalar_text(key);
  double v = 0.0;
  if (!parse_double(text, v)) fail(key, "expected " + range.describe() + ", got '" + text + "'");
  if (!range.contains(v)) fail(key, "expected " + range.describe() + ", got '" + text + "'");
  out = v;
  effective_[key] = number_node(v);
}

void Section::optional(const std::string& key, double& out, Range range) {
  if (has(key)) return required(key, out, range);
  read_.insert(key);
  effective_[key] = number_node(out);
}

void Section::optional(const std::string& key, std::optional<double>& out, Range range) {
  if (has(key)) {
    double v = 0.0;
    required(key, v, range);
    out = v;
    return;
  }
  read_.insert(key);
  if (out) effective_[key] = number_node(*out);
}

void Section::required(const std::string& key, int& out, Range range) {
  const std::string text = read_scalar_text(key);
  double v = 0.0;
  const std::string expected = "an integer" + (range.describe() == "a finite number" ? std::string() : " (" + range.describe() + ")");
  if (!parse_double(text, v) || !std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 2e9)
    fail(key, "expected " + expected + ", got '" + text + "'");
  if (!range.contains(v)) fail(key, "expected " + expected + ", got '" + text + "'");
  out = static_cast<int>(v);
  effective_[key] = out;
}

void Section::optional(const std::string& key, int& out, Range range) {
  if (has(key)) return required(key, out, range);
  read_.insert(key);
  effective_[key] = out;
}

void Section::optional(const std::string& key, std::uint64_t& out) {
  if (has(key)) {
    const std::string text = read_scalar_text(key);
    std::size_t used = 0;
    bool ok = !text.empty() && text[0] != '-';
    std::uint64_t v = 0;
    try {
      if (ok) v = std::stoull(text, &used);
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok || used != text.size()) fail(key, "expected a non-negative integer, got '" + text + "'");
    out = v;
  } else {
    read_.insert(key);
  }
  effective_[key] = out;
}

void Section::optional(const std::string& key, bool& out) {
  if (has(key)) {
    const std::string text = read_scalar_text(key);
    if (text == "true" || text == "yes" || text == "on") out = true;
    else if (text == "false" || text == "no" || text == "off") out = false;
    else fail(key, "expected true or false, got '" + text + "'");
  } else {
    read_.insert(key);
  }
  effective_[key] = out;
}

void Section::required(const std::string& key, std::string& out) {
  out = read_scalar_text(key);
  if (out.empty()) fail(key, "expected a non-empty string");
  effective_[key] = out;
}

void Section::optional(const std::string& key, std::string& out) {
  if (has(key)) return required(key, out);
  read_.insert(key);
  effective_[key] = out;
}

void Section::required(const std::string& key, std::vector<double>& out, std::size_t size, Range range) {
  YAML::Node n = lookup(key, true);
  const std::string expected = "a list of " + std::to_string(size) + " numbers, each " + range.describe();
  if (!n.IsSequence() || n.size() != size) fail(key, "expected " + expected);
  std::vector<double> values;
  for (std::size_t i = 0; i < size; ++i) {
    double v = 0.0;
    if (!n[i].IsScalar() || !parse_double(n[i].Scalar(), v) || !range.contains(v))
      fail(key, "expected " + expected + ", got '" + (n[i].IsScalar() ? n[i].Scalar() : std::string("?")) +
                    "' at index " + std::to_string(i));
    values.push_back(v);
  }
  out = values;
  YAML::Node eff(YAML::NodeType::Sequence);
  for (double v : values) eff.push_back(number_node(v));
  eff.SetStyle(YAML::EmitterStyle::Flow);
  effective_[key] = eff;
}

void Section::optional(const std::string& key, std::vector<double>& out, std::size_t size, Range range) {
  if (has(key)) return required(key, out, size, range);
  read_.insert(key);
  YAML::Node eff(YAML::NodeType::Sequence);
  for (double v : out) eff.push_back(number_node(v));
  eff.SetStyle(YAML::EmitterStyle::Flow);
  effective_[key] = eff;
}

void Section::required_list(const std::string& key, std::vector<double>& out, Range range) {
  YAML::Node n = lookup(key, true);
  if (!n.IsSequence() || n.size() == 0) fail(key, "expected a non-empty list of numbers, each " + range.describe());
  required(key, out, n.size(), range);
}

void Section::required_path(const std::string& key, std::filesystem::path& out, bool must_exist) {
  const std::string text = read_scalar_text(key);
  std::filesystem::path p(text);
  if (p.is_relative()) p = directory_ / p;
  p = p.lexically_normal();
  if (must_exist && !std::filesystem::exists(p))
    fail(key, "file '" + text + "' not found (looked for " + p.string() + ")");
  out = p;
  // The effective configuration holds absolute paths, so that it can be read again from anywhere.
  effective_[key] = std::filesystem::absolute(p).lexically_normal().string();
}

void Section::optional_path(const std::string& key, std::filesystem::path& out, bool must_exist) {
  if (has(key)) return required_path(key, out, must_exist);
  read_.insert(key);
  if (!out.empty()) effective_[key] = out.string();
}

Section Section::child(const std::string& key) {
  YAML::Node n = lookup(key, true);
  if (!n.IsMap()) fail(key, "expected a mapping of keys");
  // yaml-cpp: Node::operator= rewrites the node it refers to; reset() only re-points the handle.
  YAML::Node eff = effective_[key];
  if (!eff.IsMap()) {
    effective_[key] = YAML::Node(YAML::NodeType::Map);
    eff.reset(effective_[key]);
  }
  return Section(n, file_, key_path(key), directory_, eff);
}

std::optional<Section> Section::child_optional(const std::string& key) {
  if (!has(key)) {
    read_.insert(key);
    return std::nullopt;
  }
  return child(key);
}

Section Section::child_or_empty(const std::string& key) {
  if (has(key)) return child(key);
  read_.insert(key);
  effective_[key] = YAML::Node(YAML::NodeType::Map);
  return Section(YAML::Node(YAML::NodeType::Map), file_, key_path(key), directory_, effective_[key]);
}

std::vector<Section> Section::list(const std::string& key, bool required) {
  std::vector<Section> out;
  if (!has(key)) {
    read_.insert(key);
    if (required) fail(key, "missing required key; expected a list of mappings");
    return out;
  }
  YAML::Node n = lookup(key, true);
  if (!n.IsSequence() || n.size() == 0) fail(key, "expected a non-empty list of mappings");
  YAML::Node eff(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < n.size(); ++i) eff.push_back(YAML::Node(YAML::NodeType::Map));
  effective_[key] = eff;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_path = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      Section parent(node_, file_, path_, directory_, effective_);
      parent.fail(key, "item " + std::to_string(i) + " is not a mapping of keys");
    }
    out.emplace_back(n[i], file_, item_path, directory_, eff[i]);
  }
  return out;
}

std::string Section::describe_choices(const std::vector<std::string>& names) const {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += (i + 1 == names.size()) ? " or " : ", ";
    out += "'" + names[i] + "'";
  }
  return out;
}

void Section::finish() {
  if (!node_.IsMap()) return;
  std::vector<std::string> unknown;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (!read_.count(k)) unknown.push_back(k);
  }
  if (unknown.empty()) return;
  std::vector<std::string> allowed(read_.begin(), read_.end());
  fail(unknown.front(), "unknown key '" + unknown.front() + "'; allowed here: " + describe_choices(allowed));
}

std::string to_yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << node;
  return std::string(out.c_str()) + "\n";
}

void set_by_path(YAML::Node& root, const std::string& path, const YAML::Node& value, const std::string& source) {
  // Split "a.b[2].c" into tokens; an index follows its key.
  struct Token {
    std::string key;
    std::optional<std::size_t> index;
  };
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < path.size()) {
    Token t;
    while (i < path.size() && path[i] != '.' && path[i] != '[') t.key += path[i++];
    if (t.key.empty()) throw base::InputError(source, path, "malformed key path (expected e.g. 'wind.speed' or 'cars[1].gap')");
    if (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw base::InputError(source, path, "malformed key path: missing ']'");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos)
        throw base::InputError(source, path, "malformed key path: the index '" + digits + "' is not a non-negative integer (the first item is [0])");
      t.index = std::stoul(digits);
      i = close + 1;
    }
    if (i < path.size() && path[i] == '.') ++i;
    tokens.push_back(t);
  }
  if (tokens.empty()) throw base::InputError(source, path, "empty key path");
  // yaml-cpp nodes are handles: operator= writes into the tree, reset() re-points the handle.
  YAML::Node cur = root;
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    const Token& t = tokens[k];
    const bool last = (k + 1 == tokens.size());
    if (!cur.IsMap() && !cur.IsNull()) throw base::InputError(source, path, "'" + t.key + "' is not inside a mapping");
    if (t.index) {
      YAML::Node seq = cur[t.key];
      if (!seq.IsSequence() || *t.index >= seq.size())
        throw base::InputError(source, path, "no item " + std::to_string(*t.index) + " in list '" + t.key + "'" +
                                                 (seq.IsSequence() ? " (it has " + std::to_string(seq.size()) + ", from [0])" : std::string()));
      if (last) {
        seq[*t.index] = value;
        return;
      }
      cur.reset(seq[*t.index]);
    } else {
      if (last) {
        cur[t.key] = value;
        return;
      }
      YAML::Node next = cur[t.key];
      if (!next.IsDefined() || next.IsNull()) {
        cur[t.key] = YAML::Node(YAML::NodeType::Map);
        next.reset(cur[t.key]);
      }
      cur.reset(next);
    }
  }
}

}  // namespace overtake::io
