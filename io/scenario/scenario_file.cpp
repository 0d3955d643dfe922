#include "io/scenario/scenario_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <regex>

#include <yaml-cpp/eventhandler.h>

#include "core/errors.hpp"
#include "io/log.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

struct PathStep {
  std::string key;  // empty for an index step
  std::size_t index = 0;
};

std::vector<PathStep> split_key(const std::string& key) {
  std::vector<PathStep> steps;
  static const std::regex part(R"(([A-Za-z0-9_]+)|\[(\d+)\])");
  for (auto it = std::sregex_iterator(key.begin(), key.end(), part); it != std::sregex_iterator(); ++it) {
    if ((*it)[1].matched) steps.push_back({(*it)[1], 0});
    else steps.push_back({"", std::stoul((*it)[2])});
  }
  return steps;
}

// Walks a path; returns an undefined node when any step is missing. Always works on a
// fresh handle so that the tree itself is never modified by a lookup.
YAML::Node walk(const YAML::Node& root, const std::string& key) {
  YAML::Node cur;
  cur.reset(root);
  for (const PathStep& s : split_key(key)) {
    const YAML::Node& c = cur;  // const access never inserts keys
    if (!c || !c.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node next;
    if (s.key.empty()) {
      if (!c.IsSequence() || s.index >= c.size()) return YAML::Node(YAML::NodeType::Undefined);
      next.reset(c[s.index]);
    } else {
      if (!c.IsMap() || !c[s.key]) return YAML::Node(YAML::NodeType::Undefined);
      next.reset(c[s.key]);
    }
    cur.reset(next);
  }
  return cur;
}

}  // namespace

std::string shown_value(const std::string& v) { return "'" + printable(v, 60) + "'"; }

bool has_control_character(const std::string& text) {
  return std::any_of(text.begin(), text.end(),
                     [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

namespace {

std::string describe(const YAML::Node& n) {
  if (!n || n.IsNull()) return "nothing";
  if (n.IsScalar()) return shown_value(n.Scalar());
  if (n.IsSequence()) return "a list";
  return "a mapping";
}

// A scenario is a few dozen lines: a bigger file is not one (and is not read into memory).
constexpr std::uintmax_t kMaxScenarioBytes = 1 << 20;

// Refuses anchors and aliases (&name, *name) before the file is loaded: an alias may repeat
// a whole subtree, and a few lines of them nested expand beyond any memory in a reader that
// copies (the scenario's keys are copied into run.json).
class NoAliases : public YAML::EventHandler {
 public:
  explicit NoAliases(const fs::path& path) : path_(path) {}
  // A scenario is one document. yaml-cpp 0.7's parser also loops for ever on some text, handing
  // out empty documents without end (found by fuzz/fuzz_scenario:
  // fuzz/regressions/fuzz_scenario/endless-documents-hang.yaml): a second document is refused.
  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents_ > 1)
      throw InputError(path_.string() + ":" + std::to_string(m.line + 1) +
                       ": a second YAML document: expected a scenario file of one document");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { check(m, a); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { refuse(m, "an alias (*name)"); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a, const std::string&) override { check(m, a); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    check(m, a);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    check(m, a);
  }
  void OnMapEnd() override {}
  void OnAnchor(const YAML::Mark& m, const std::string&) override { refuse(m, "an anchor (&name)"); }

 private:
  void check(const YAML::Mark& m, YAML::anchor_t a) const {
    if (a != YAML::NullAnchor) refuse(m, "an anchor (&name)");
  }
  [[noreturn]] void refuse(const YAML::Mark& m, const std::string& what) const {
    throw InputError(path_.string() + ":" + std::to_string(m.line + 1) + ": " + what +
                     ": YAML anchors and aliases are not accepted in a scenario (expected each value written out)");
  }
  fs::path path_;
  int documents_ = 0;
};

// yaml-cpp 0.7 loops forever on some bytes that are not UTF-8 (found by fuzz/fuzz_scenario:
// fuzz/regressions/fuzz_scenario/invalid-utf8-hang.yaml), so text that is not UTF-8, or
// holds a NUL, is refused before it reaches the parser.
void require_utf8(const std::string& text, const fs::path& path) {
  std::size_t line = 1, k = 0;
  while (k < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool ok = n > 0 && c != 0 && k + n <= text.size() && !(n == 2 && c < 0xc2);
    for (std::size_t m = 1; ok && m < n; ++m) ok = (static_cast<unsigned char>(text[k + m]) & 0xc0) == 0x80;
    if (!ok) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02x", c);
      throw InputError(path.string() + ":" + std::to_string(line) + ": byte " + byte +
                       (c == 0 ? " (NUL)" : "") + ": expected a scenario file of UTF-8 text");
    }
    if (c == '\n') ++line;
    k += n;
  }
}

YAML::Node load_yaml(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string() + ": scenario file not found");
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string() + ": expected a scenario file, not a folder or device");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (!ec && bytes > kMaxScenarioBytes)
    throw InputError(path.string() + ": " + std::to_string(bytes) + " bytes: expected a scenario file of at most 1 MiB");
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  require_utf8(text, path);
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      NoAliases handler(path);
      while (parser.HandleNextDocument(handler)) {
      }
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path.string() + ":" + std::to_string(e.mark.line + 1) +
                     ": malformed YAML: " + e.msg);
  }
}

// A key as written in the file: a plain name (the key paths of messages are built of them).
std::string key_name(const YAML::Node& key, const std::string& prefix, const fs::path& file) {
  // Not std::regex: it recurses once per character, and a 200 kB key overflowed the stack.
  // ASCII letters, digits and _ (stricter than plain_name: '.' and '-' would break key paths),
  // at most 64 characters: a key goes into every message about it.
  auto plain = [](const std::string& k) {
    return !k.empty() && k.size() <= 64 && std::all_of(k.begin(), k.end(), [](char c) {
             return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
           });
  };
  if (key.IsScalar() && plain(key.Scalar())) return key.Scalar();
  throw InputError(file.string() + ":" + std::to_string(key.Mark().line + 1) + ": " +
                   (prefix.empty() ? std::string("at the top") : "under key '" + prefix + "'") +
                   ": expected a key name of letters, digits and _ (at most 64), got " + describe(key) + " as a key");
}

// Every key under a value taken whole (a list, a free mapping) is a plain name too.
void check_key_names(const YAML::Node& n, const std::string& path, const fs::path& file) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it)
      check_key_names(it->second, path + "." + key_name(it->first, path, file), file);
  } else if (n.IsSequence()) {
    for (std::size_t k = 0; k < n.size(); ++k) check_key_names(n[k], path + "[" + std::to_string(k) + "]", file);
  }
}

// Lays `over` onto `base` (a clone of the defaults). A mapping in the defaults with keys is
// closed: the scenario may only set those keys. An empty mapping is open (free keys).
void merge(YAML::Node base, const YAML::Node& over, const std::string& prefix, const fs::path& file) {
  for (auto it = over.begin(); it != over.end(); ++it) {
    const std::string key = key_name(it->first, prefix, file);
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const YAML::Node& cbase = base;
    const YAML::Node def = cbase[key];
    if (!def) {
      std::string known;
      for (auto d = base.begin(); d != base.end(); ++d)
        known += (known.empty() ? "" : ", ") + d->first.as<std::string>();
      throw InputError(file.string() + ":" + std::to_string(it->first.Mark().line + 1) +
                       ": unknown key '" + path + "' (expected one of: " + known + ")");
    }
    if (def.IsMap() && def.size() > 0) {
      if (!it->second.IsMap())
        throw InputError(file.string() + ":" + std::to_string(it->second.Mark().line + 1) +
                         ": key '" + path + "': expected a mapping of its sub-keys, got " +
                         describe(it->second));
      YAML::Node sub = base[key];
      merge(sub, it->second, path, file);
    } else {
      check_key_names(it->second, path, file);
      base[key] = YAML::Clone(it->second);
    }
  }
}

}  // namespace

fs::path ScenarioFile::default_defaults_path() {
  if (const char* env = std::getenv("TIDEPLAN_DEFAULTS")) return env;
  return fs::path(TIDEPLAN_CONFIG_DIR) / "defaults.yaml";
}

ScenarioFile ScenarioFile::load(const fs::path& scenario, const fs::path& defaults) {
  ScenarioFile f;
  f.scenario_path_ = scenario;
  f.defaults_path_ = defaults;
  f.defaults_ = load_yaml(defaults);
  f.scenario_ = load_yaml(scenario);
  if (f.scenario_.IsNull()) f.scenario_ = YAML::Node(YAML::NodeType::Map);
  if (!f.scenario_.IsMap())
    throw InputError(scenario.string() + ":1: expected a mapping of scenario keys, got " +
                     describe(f.scenario_));
  f.merged_ = YAML::Clone(f.defaults_);
  merge(f.merged_, f.scenario_, "", scenario);
  return f;
}

YAML::Node ScenarioFile::node(const std::string& key) const { return walk(merged_, key); }

bool ScenarioFile::is_null(const std::string& key) const {
  const YAML::Node n = node(key);
  return !n || n.IsNull() || (n.IsScalar() && n.Scalar().empty());
}

std::string ScenarioFile::where(const std::string& key) const {
  // The deepest prefix of the key that the scenario itself sets gives the line.
  std::string probe = key;
  while (!probe.empty()) {
    const YAML::Node n = walk(scenario_, probe);
    if (n && n.IsDefined()) return scenario_path_.string() + ":" + std::to_string(n.Mark().line + 1);
    const auto cut = probe.find_last_of(".[");
    probe = cut == std::string::npos ? "" : probe.substr(0, cut);
  }
  const YAML::Node d = walk(defaults_, key);
  if (d && d.IsDefined()) return defaults_path_.string() + ":" + std::to_string(d.Mark().line + 1);
  return scenario_path_.string();
}

void ScenarioFile::fail(const std::string& key, const std::string& expected) const {
  throw InputError(where(key) + ": key '" + key + "': expected " + expected + ", got " +
                   describe(node(key)));
}

std::string ScenarioFile::text(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n || n.IsNull()) return "";
  if (!n.IsScalar()) fail(key, "a text value");
  return n.Scalar();
}

std::string ScenarioFile::choice(const std::string& key, const std::vector<std::string>& allowed) const {
  const std::string v = text(key);
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
  fail(key, "one of " + list);
}

double ScenarioFile::number(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n || !n.IsScalar()) fail(key, "a number");
  try {
    std::size_t used = 0;
    const double v = std::stod(n.Scalar(), &used);
    if (used != n.Scalar().size() || !std::isfinite(v)) fail(key, "a finite number");
    return v;
  } catch (const std::logic_error&) {
    fail(key, "a number");
  }
}

double ScenarioFile::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) fail(key, "a positive number");
  return v;
}

double ScenarioFile::positive_at_most(const std::string& key, double at_most, const std::string& unit) const {
  const double v = number(key);
  char range[80];
  std::snprintf(range, sizeof range, "a positive number of at most %g %s", at_most, unit.c_str());
  if (!(v > 0 && v <= at_most)) fail(key, range);
  return v;
}

double ScenarioFile::non_negative(const std::string& key) const {
  const double v = number(key);
  if (!(v >= 0)) fail(key, "a number >= 0");
  return v;
}

std::optional<double> ScenarioFile::optional_number(const std::string& key) const {
  if (is_null(key)) return std::nullopt;
  return number(key);
}

int ScenarioFile::integer(const std::string& key) const {
  const double v = number(key);
  if (v != std::floor(v) || std::fabs(v) > 1e9) fail(key, "a whole number");
  return static_cast<int>(v);
}

bool ScenarioFile::flag(const std::string& key) const {
  const YAML::Node n = node(key);
  if (n && n.IsScalar()) {
    const std::string s = n.Scalar();
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
  }
  fail(key, "true or false");
}

double ScenarioFile::duration_s(const std::string& key) const {
  const YAML::Node n = node(key);
  std::optional<double> d;
  if (n && n.IsScalar()) {
    try {
      d = parse_duration_s(n.Scalar());
    } catch (const std::exception&) {  // a number beyond a double ("1" and 400 zeros)
      d.reset();
    }
  }
  if (!d || !std::isfinite(*d)) fail(key, "a duration such as 12h, 10min or 90s");
  if (*d > kMaxDurationS) fail(key, "a duration of at most 3650d");
  return *d;
}

std::optional<UtcSeconds> parse_calendar_time(const std::string& text) {
  // parse_iso8601 takes any day up to 31 (2018-02-31 would be 2018-03-03): the day must
  // exist in its month.
  static const std::regex date(R"(^\s*(\d{4})-(\d{2})-(\d{2}))");
  if (text.size() > kMaxTimeText) return std::nullopt;  // std::regex would recurse per character
  std::smatch m;
  if (!std::regex_search(text, m, date)) return std::nullopt;
  const int year = std::stoi(m[1]), month = std::stoi(m[2]), day = std::stoi(m[3]);
  if (month < 1 || month > 12 || day < 1) return std::nullopt;
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  if (day > kDays[month - 1] + (month == 2 && leap)) return std::nullopt;
  try {
    return parse_iso8601(text);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

UtcSeconds ScenarioFile::time(const std::string& key) const {
  const YAML::Node n = node(key);
  if (n && n.IsScalar())
    if (const auto t = parse_calendar_time(n.Scalar())) return *t;
  fail(key, "an ISO 8601 UTC time of a day that exists, such as 2018-09-13T23:27Z");
}

std::string ScenarioFile::path_text(const std::string& key) const {
  const std::string s = text(key);
  if (has_control_character(s)) fail(key, "a path without control characters (newline, tab)");
  return s;
}

fs::path ScenarioFile::file_path(const std::string& key) const {
  const std::string s = path_text(key);
  if (s.empty()) return {};
  const fs::path p(s);
  return p.is_absolute() ? p : scenario_path_.parent_path() / p;
}

std::size_t ScenarioFile::list_size(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n || n.IsNull()) return 0;
  if (!n.IsSequence()) fail(key, "a list");
  return n.size();
}

std::vector<std::string> ScenarioFile::text_list(const std::string& key) const {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < list_size(key); ++k)
    out.push_back(text(key + "[" + std::to_string(k) + "]"));
  return out;
}

std::vector<std::string> ScenarioFile::map_keys(const std::string& key) const {
  const YAML::Node n = node(key);
  std::vector<std::string> out;
  if (!n || n.IsNull()) return out;
  if (!n.IsMap()) fail(key, "a mapping");
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (!it->first.IsScalar()) fail(key, "a mapping whose keys are names");
    out.push_back(it->first.Scalar());
  }
  return out;
}

}  // namespace tideplan
