#pragma once
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace oxfric::test {

inline std::string source_path(const std::string& rel) { return std::string(OXFRIC_SOURCE_DIR) + "/" + rel; }

// A fresh folder per test.
inline std::filesystem::path fresh_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto d = std::filesystem::temp_directory_path() /
           ("oxfric_" + tag + "_" + info->test_suite_name() + "_" + info->name());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void write_text(const std::filesystem::path& p, const std::string& s) { std::ofstream(p) << s; }

// A tiny probe scene (absolute paths), with optional extra YAML lines appended.
inline std::string tiny_scene(const std::string& cif, const std::string& ff,
                              const std::string& z = "{start: 0.5, stop: 3.0, step: 0.02}",
                              const std::string& extra = "") {
  return "schema: oxfric/probe-scene\nversion: 1\nname: tiny\ncif: " + cif + "\nforcefield: " + ff +
         "\nupper_cells: [1, 1, 1]\nlower_cells: [3, 2, 1]\nz_scan: " + z +
         "\nlateral_scan: {half_range: 0.2, step: 0.02}\nfit_window: 0.2\nfit_windows: [0.1, 0.2]\n" +
         "interaction: {lj_cutoff: 8.0, coulomb: {method: dsf, cutoff: 8.0, alpha: 0.2}}\n" + extra;
}

}  // namespace oxfric::test
