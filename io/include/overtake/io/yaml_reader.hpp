// Checked reading of YAML files into plain options structs.
//
// Every module that reads a YAML file (scenarios, vehicle specs, campaigns, sweeps) goes through
// this reader, so every bad input gets the same kind of message: the file, the key path, the
// line, the bad value and what is allowed. A Section also records the effective value of every
// key it reads (defaults included), which is what the tools echo and store in output files, and
// it refuses keys that nobody read.
//
//   YamlDocument doc = YamlDocument::load("scenario.yaml");
//   Section root = doc.root();
//   root.required("duration", time.duration, Range::positive());
//   root.optional("step", time.step, Range::positive());
//   root.finish();   // unknown keys -> InputError listing the keys allowed here
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "overtake/base/error.hpp"

namespace overtake::io {

/// Allowed interval of a number; every number must also be finite.
/// A number as messages write it (six significant digits; "inf" for an infinity).
std::string number_text(double v);
/// A number as a YAML scalar of 12 significant digits (1.225, not 1.2250000000000001): what the
/// effective configurations and the written campaign files hold.
YAML::Node number_node(double v);

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, true}; }
  bool contains(double v) const;
  std::string describe() const;  ///< e.g. "a finite number in (0, inf)"
};

/// A parsed YAML file and the effective configuration read from it.
class YamlDocument {
 public:
  /// Parses `path`; a missing file or a YAML syntax error is an InputError naming the file.
  static YamlDocument load(const std::filesystem::path& path);
  /// Parses text, reported as `display_name` in errors (tests, command-line snippets).
  static YamlDocument from_string(const std::string& text, std::string display_name);
  /// Wraps an already built node (campaign runs: base scenario plus overrides).
  static YamlDocument from_node(YAML::Node node, std::string display_name, std::filesystem::path directory);

  class Section root();
  const std::string& name() const { return name_; }
  /// Folder that relative paths in the file are resolved against.
  const std::filesystem::path& directory() const { return directory_; }
  void set_directory(std::filesystem::path directory) { directory_ = std::move(directory); }
  const YAML::Node& node() const { return node_; }
  /// A deep copy to apply overrides to; re-parsed from the text when there is one, so that
  /// error messages keep their line numbers.
  YAML::Node fresh_copy() const;

 private:
  YamlDocument(YAML::Node node, std::string name, std::filesystem::path directory);
  YAML::Node node_;
  std::string name_;
  std::filesystem::path directory_;
  std::string text_;
};

/// A mapping inside a YAML document, read key by key with checks.
class Section {
 public:
  Section(YAML::Node node, std::string file, std::string path, std::filesystem::path directory,
          YAML::Node effective);

  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  const std::filesystem::path& directory() const { return directory_; }
  /// Every key read so far with the value used (defaults included).
  const YAML::Node& effective() const { return effective_; }

  // Numbers: finite, inside `range`. `optional` keeps the value already in `out` as the default.
  void required(const std::string& key, double& out, Range range = Range::any());
  void optional(const std::string& key, double& out, Range range = Range::any());
  void required(const std::string& key, int& out, Range range = Range::any());
  void optional(const std::string& key, int& out, Range range = Range::any());
  void optional(const std::string& key, std::uint64_t& out);
  void optional(const std::string& key, bool& out);
  void required(const std::string& key, std::string& out);
  void optional(const std::string& key, std::string& out);
  void optional(const std::string& key, std::optional<double>& out, Range range = Range::any());
  /// A fixed-size vector of numbers, e.g. a hardpoint [x, y, z].
  void required(const std::string& key, std::vector<double>& out, std::size_t size, Range range = Range::any());
  void optional(const std::string& key, std::vector<double>& out, std::size_t size, Range range = Range::any());
  /// A list of numbers of any non-zero length.
  void required_list(const std::string& key, std::vector<double>& out, Range range = Range::any());
  /// A file path, resolved against the document's folder; must exist when `must_exist`.
  void required_path(const std::string& key, std::filesystem::path& out, bool must_exist = true);
  void optional_path(const std::string& key, std::filesystem::path& out, bool must_exist = true);

  /// One of `choices` (YAML spelling -> value).
  template <class E>
  void required_enum(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& choices) {
    read_enum(key, out, choices, true);
  }
  template <class E>
  void optional_enum(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& choices) {
    read_enum(key, out, choices, false);
  }

  /// A nested mapping. `child_optional` returns nullopt when absent.
  Section child(const std::string& key);
  std::optional<Section> child_optional(const std::string& key);
  /// A nested mapping whose keys all have defaults: an absent one reads as an empty mapping, so
  /// the defaults still appear in the effective configuration.
  Section child_or_empty(const std::string& key);
  /// A list of mappings.
  std::vector<Section> list(const std::string& key, bool required = true);

  /// Throws InputError listing the allowed keys when the mapping holds a key nobody read.
  void finish();
  /// An InputError located at this section (or one of its keys).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  template <class E>
  void read_enum(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& choices,
                 bool required);
  std::string read_scalar_text(const std::string& key);
  std::string key_path(const std::string& key) const;
  std::string describe_choices(const std::vector<std::string>& names) const;
  YAML::Node lookup(const std::string& key, bool required);
  std::string current_text(const std::string& key, const std::string& fallback) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::filesystem::path directory_;
  YAML::Node effective_;
  std::set<std::string> read_;
};

template <class E>
void Section::read_enum(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& choices,
                        bool required) {
  std::vector<std::string> names;
  for (const auto& c : choices) names.push_back(c.first);
  if (!has(key)) {
    if (required) fail(key, "missing required key; expected one of " + describe_choices(names));
    read_.insert(key);
    for (const auto& c : choices)
      if (c.second == out) effective_[key] = c.first;
    return;
  }
  const std::string text = read_scalar_text(key);
  for (const auto& c : choices) {
    if (c.first == text) {
      out = c.second;
      effective_[key] = c.first;
      return;
    }
  }
  fail(key, "expected one of " + describe_choices(names) + ", got '" + text + "'");
}

/// Emits a node as block YAML text (the effective configuration echoed and stored in outputs).
std::string to_yaml_text(const YAML::Node& node);

/// Sets `path` (e.g. "wind.speed", "cars[1].gap") in `root` to the YAML scalar or flow text
/// `value`; creates missing mappings. Used by command-line overrides, campaigns and sweeps.
/// Throws InputError (file `source`) for a malformed path or an index past a list's end.
void set_by_path(YAML::Node& root, const std::string& path, const YAML::Node& value, const std::string& source);

}  // namespace overtake::io
