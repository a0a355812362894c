#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cgtest {
namespace fs = std::filesystem;

inline fs::path source_dir() { return fs::path(OXFRIC_SOURCE_DIR); }
inline std::string data(const std::string& rel) { return (source_dir() / "data" / rel).string(); }
inline std::string preset() { return data("presets/paper-k.yaml"); }
inline std::string system_file(const std::string& name) { return data("systems/" + name + ".yaml"); }

// Folders made by temp_dir(), removed when the test program exits.
inline std::vector<fs::path>& made_dirs() {
  static struct Cleaner {
    std::vector<fs::path> dirs;
    ~Cleaner() {
      std::error_code ec;
      for (const auto& d : dirs) fs::remove_all(d, ec);
    }
  } cleaner;
  return cleaner.dirs;
}

// A fresh, empty folder per test.
inline fs::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::temp_directory_path() /
               ("oxfric_cg_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" +
                info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  made_dirs().push_back(d);
  return d;
}
inline void write(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << s;
}
inline std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
// Replaces the first occurrence of 'from' (which must exist) in text.
inline std::string replace(std::string text, const std::string& from, const std::string& to) {
  auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "test set-up: '" << from << "' not found";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}
inline bool contains(const std::string& hay, const std::string& needle) {
  return hay.find(needle) != std::string::npos;
}
}  // namespace cgtest
