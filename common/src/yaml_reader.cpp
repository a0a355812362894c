#include "oxfric/common/yaml_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "oxfric/common/errors.hpp"
#include "oxfric/common/format.hpp"

namespace oxfric {

YamlFile load_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  YamlFile f{path, ss.str(), {}};
  try {
    f.root = YAML::Load(f.content);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", "malformed YAML at line " + std::to_string(e.mark.line + 1) +
                                   ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!f.root.IsMap()) throw InputError(path, "", "expected a YAML map at the top level");
  return f;
}

Reader::Reader(std::string file, YAML::Node node, std::string key_path)
    : file_(std::move(file)), node_(node), path_(std::move(key_path)),
      used_(std::make_shared<std::set<std::string>>()) {
  if (!node_.IsMap()) throw InputError(file_, path_, "expected a map");
}

std::string Reader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void Reader::fail(const std::string& key, const std::string& what) const {
  throw InputError(file_, key_path(key), what);
}

bool Reader::has(const std::string& key) const {
  used_->insert(key);
  return static_cast<bool>(node_[key]) && !node_[key].IsNull();
}

std::vector<std::string> Reader::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

YAML::Node Reader::get(const std::string& key) const {
  used_->insert(key);
  YAML::Node n = node_[key];
  if (!n || n.IsNull()) fail(key, "missing required key");
  return n;
}

static bool parse_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return true;
}

double Reader::number(const std::string& key) const {
  YAML::Node n = get(key);
  double v = 0;
  if (!parse_double(n, v)) fail(key, "expected a number");
  if (!std::isfinite(v)) fail(key, "expected a finite number");
  return v;
}

double Reader::positive(const std::string& key) const {
  double v = number(key);
  if (!(v > 0)) fail(key, "must be > 0 (got " + format_number(v) + ")");
  return v;
}

double Reader::non_negative(const std::string& key) const {
  double v = number(key);
  if (v < 0) fail(key, "must be >= 0 (got " + format_number(v) + ")");
  return v;
}

long Reader::integer(const std::string& key) const {
  YAML::Node n = get(key);
  long v = 0;
  try {
    v = n.as<long>();
  } catch (const YAML::Exception&) {
    fail(key, "expected an integer");
  }
  return v;
}

long Reader::positive_integer(const std::string& key) const {
  long v = integer(key);
  if (v <= 0) fail(key, "must be a positive integer (got " + std::to_string(v) + ")");
  return v;
}

std::string Reader::string(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.as<std::string>();
}

bool Reader::boolean(const std::string& key) const {
  YAML::Node n = get(key);
  bool v = false;
  try {
    v = n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false");
  }
  return v;
}

std::vector<double> Reader::numbers(const std::string& key, std::size_t expected_size) const {
  YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0;
    if (!parse_double(n[i], v) || !std::isfinite(v))
      fail(key, "element " + std::to_string(i) + " is not a finite number");
    out.push_back(v);
  }
  if (expected_size && out.size() != expected_size)
    fail(key, "expected " + std::to_string(expected_size) + " numbers, got " +
                  std::to_string(out.size()));
  return out;
}

std::vector<long> Reader::integers(const std::string& key, std::size_t expected_size) const {
  YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "expected a list of integers");
  std::vector<long> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    try {
      out.push_back(n[i].as<long>());
    } catch (const YAML::Exception&) {
      fail(key, "element " + std::to_string(i) + " is not an integer");
    }
  }
  if (expected_size && out.size() != expected_size)
    fail(key, "expected " + std::to_string(expected_size) + " integers, got " +
                  std::to_string(out.size()));
  return out;
}

std::vector<std::string> Reader::strings(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "expected a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) fail(key, "element " + std::to_string(i) + " is not a string");
    out.push_back(n[i].as<std::string>());
  }
  return out;
}

Reader Reader::map(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsMap()) fail(key, "expected a map");
  return Reader(file_, n, key_path(key));
}

double Reader::quantity(const std::string& key, const std::string& expected_unit) const {
  return quantity_with_error(key, expected_unit).first;
}

std::pair<double, double> Reader::quantity_with_error(const std::string& key,
                                                      const std::string& expected_unit) const {
  Reader q = map(key);
  std::string unit = q.string("unit");
  if (unit != expected_unit)
    fail(key, "expected unit '" + expected_unit + "', got '" + unit + "'");
  double value = q.number("value");
  double error = q.has("error") ? q.non_negative("error") : 0.0;
  return {value, error};
}

double Reader::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}
long Reader::integer_or(const std::string& key, long fallback) const {
  return has(key) ? integer(key) : fallback;
}
std::string Reader::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}
bool Reader::boolean_or(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}

std::string Reader::choice(const std::string& key, const std::vector<std::string>& choices) const {
  std::string v = string(key);
  for (const auto& c : choices)
    if (v == c) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "unknown value '" + v + "' (expected one of: " + list + ")");
}

std::string Reader::choice_or(const std::string& key, const std::vector<std::string>& choices,
                              const std::string& fallback) const {
  return has(key) ? choice(key, choices) : fallback;
}

void Reader::allow(const std::string& key) const { used_->insert(key); }

void Reader::reject_unknown() const {
  for (const auto& kv : node_) {
    std::string k = kv.first.as<std::string>();
    if (!used_->count(k)) fail(k, "unknown key (misspelt, or not part of this schema)");
  }
}

}  // namespace oxfric
