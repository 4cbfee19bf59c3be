#include "overtake/vehicle/tire/tir_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"

namespace overtake::vehicle::tire {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

std::string where(const std::string& section, const std::string& key) { return "[" + section + "] " + key; }

}  // namespace

TirFile TirFile::load(const std::filesystem::path& path) {
  return parse(base::read_input_file(path, "tire property file (.tir)"), path.string());
}

TirFile TirFile::parse(const std::string& text, std::string display_name) {
  TirFile file;
  file.name_ = std::move(display_name);
  std::istringstream in(text);
  std::string line;
  std::string section;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string lineno = "line " + std::to_string(number);
    std::string body = trim(line);
    if (body.empty() || body[0] == '$' || body[0] == '!' || body[0] == '{') continue;
    // Until its first [SECTION] the file may be anything: nothing of it is echoed.
    if (section.empty() && body[0] != '[')
      throw base::InputError(file.name_, lineno,
                             "not a tire property file (.tir): expected a [SECTION] header (e.g. [MDI_HEADER]) before any key");
    if (body[0] == '[') {
      const auto close = body.find(']');
      if (close == std::string::npos || close == 1)
        throw base::InputError(file.name_, lineno, "malformed section header '" + body + "'; expected [NAME]");
      section = upper(trim(body.substr(1, close - 1)));
      file.sections_[section];
      continue;
    }
    const auto eq = body.find('=');
    if (eq == std::string::npos) {
      // Table rows (e.g. the [SHAPE] section) are numbers without '='; anything else is an error.
      if (!section.empty() && (std::isdigit(static_cast<unsigned char>(body[0])) || body[0] == '-' || body[0] == '.'))
        continue;
      throw base::InputError(file.name_, lineno, "expected 'KEY = value', got '" + body + "'");
    }
    if (section.empty())
      throw base::InputError(file.name_, lineno, "key outside any [SECTION]: '" + body + "'");
    const std::string key = upper(trim(body.substr(0, eq)));
    if (key.empty()) throw base::InputError(file.name_, lineno, "empty key in '" + body + "'");
    std::string value = trim(body.substr(eq + 1));
    Entry entry;
    entry.line = number;
    if (!value.empty() && value[0] == '\'') {
      const auto endq = value.find('\'', 1);
      if (endq == std::string::npos)
        throw base::InputError(file.name_, where(section, key) + " (" + lineno + ")", "unterminated quoted string " + value);
      entry.raw = value.substr(1, endq - 1);
      entry.quoted = true;
    } else {
      const auto comment = value.find('$');
      entry.raw = trim(comment == std::string::npos ? value : value.substr(0, comment));
    }
    auto& keys = file.sections_[section];
    if (keys.count(key))
      throw base::InputError(file.name_, where(section, key) + " (" + lineno + ")",
                             "duplicate key (first at line " + std::to_string(keys[key].line) + ")");
    keys[key] = entry;
  }
  return file;
}

const TirFile::Entry* TirFile::find(const std::string& section, const std::string& key) const {
  const auto s = sections_.find(upper(section));
  if (s == sections_.end()) return nullptr;
  const auto k = s->second.find(upper(key));
  return k == s->second.end() ? nullptr : &k->second;
}

bool TirFile::has(const std::string& section, const std::string& key) const { return find(section, key) != nullptr; }

void TirFile::fail(const std::string& section, const std::string& key, const std::string& message) const {
  const Entry* e = find(section, key);
  std::string path = where(upper(section), upper(key));
  if (e) path += " (line " + std::to_string(e->line) + ")";
  throw base::InputError(name_, path, message);
}

double TirFile::number(const std::string& section, const std::string& key) const {
  const Entry* e = find(section, key);
  if (!e) fail(section, key, "missing required key; expected a finite number");
  double v = 0.0;
  const char* first = e->raw.data();
  const char* last = first + e->raw.size();
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (e->quoted || ec != std::errc() || ptr != last || !std::isfinite(v))
    fail(section, key, "expected a finite number, got '" + e->raw + "'");
  return v;
}

double TirFile::number_or(const std::string& section, const std::string& key, double fallback) const {
  return has(section, key) ? number(section, key) : fallback;
}

std::string TirFile::text(const std::string& section, const std::string& key) const {
  const Entry* e = find(section, key);
  if (!e) fail(section, key, "missing required key; expected a quoted string");
  return e->raw;
}

}  // namespace overtake::vehicle::tire
