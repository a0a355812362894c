#pragma once
// Internal helpers: strict reading of {value, unit[, error][, source]} maps with unit
// conversion, and shortest round-trip number text for the writer.
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "oxfric/coarsegrain/params.hpp"
#include "oxfric/common/yaml_reader.hpp"

namespace oxfric::coarsegrain::detail {

// Accepted units for one key and their factor to SI.
using Units = std::vector<std::pair<std::string, double>>;

struct QuantityRules {
  bool error_allowed = true;
  bool source_allowed = true;
  bool source_required = false;
  bool positive = true;   // value must be > 0
  bool strict = true;     // reject other keys in the quantity map
};

// Reads r[key] = {value, unit, error?, source?}; converts value and error to SI.
// The returned Quantity carries the SI unit name (units.front() must be the SI one
// when si_unit is empty).
Quantity read_quantity(const Reader& r, const std::string& key, const Units& units,
                       const std::string& si_unit, QuantityRules rules = {});

// Reads r[key] = {value: [x, y, z], unit: U} with U == unit.
std::vector<double> read_vector(const Reader& r, const std::string& key, const std::string& unit,
                                std::size_t n);

// A positive integer r[key] that also fits below max (an implausibly large count is an error).
int read_count(const Reader& r, const std::string& key, long max);

// Checks r["schema"] == schema and r["version"] == version.
void check_schema(const Reader& r, const std::string& schema, long version);

// Shortest text that reads back as exactly v.
std::string number_text(double v);

// key: {value: v[, error: e], unit: u[, source: s]}
void emit_q(YAML::Emitter& out, const std::string& key, const Quantity& q, bool with_error);

}  // namespace oxfric::coarsegrain::detail
