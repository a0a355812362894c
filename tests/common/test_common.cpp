#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "oxfric/common/atomic_file.hpp"
#include "oxfric/common/errors.hpp"
#include "oxfric/common/hash.hpp"
#include "oxfric/common/units.hpp"
#include "oxfric/common/yaml_reader.hpp"

namespace fs = std::filesystem;
using namespace oxfric;

namespace {
fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() /
               ("oxfric_common_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }
}  // namespace

TEST(Units, EvPerSquareAngstromInNewtonPerMetre) {
  EXPECT_NEAR(units::eV_per_A2_in_N_per_m, 16.02176634, 1e-12);
  EXPECT_NEAR(units::kcal_per_mol_in_eV, 0.0433641, 1e-7);
}

TEST(Yaml, MissingFileNamesThePath) {
  try {
    load_yaml_file("/nonexistent/x.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml"), std::string::npos);
  }
}

TEST(Yaml, MalformedFileGivesLine) {
  auto d = temp_dir();
  write(d / "bad.yaml", "a: 1\nb: [1, 2\n");
  try {
    load_yaml_file((d / "bad.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
  }
}

TEST(Yaml, ReaderNamesKeyPathAndChecksValues) {
  auto d = temp_dir();
  write(d / "s.yaml", "outer:\n  k: -1\n  q: {value: 2.5, unit: N/m}\n  typo: 3\n");
  auto f = load_yaml_file((d / "s.yaml").string());
  Reader r = Reader::root(f);
  Reader outer = r.map("outer");
  try {
    outer.positive("k");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "outer.k");
    EXPECT_NE(std::string(e.what()).find("must be > 0"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(outer.quantity("q", "N/m"), 2.5);
  EXPECT_THROW(outer.quantity("q", "eV"), InputError);
  EXPECT_THROW(outer.number("absent"), InputError);
  try {
    outer.reject_unknown();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "outer.typo");
  }
  outer.allow("typo");
  EXPECT_NO_THROW(outer.reject_unknown());
}

TEST(AtomicFile, WritesWholeFileOrNothing) {
  auto d = temp_dir();
  fs::path target = d / "out.yaml";
  {
    AtomicFile f(target);
    f.stream() << "partial";
    EXPECT_FALSE(fs::exists(target));
    // destroyed without commit: nothing appears, temp removed
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(d));
  write_file_atomic(target, "whole\n");
  std::ifstream in(target);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "whole");
}

TEST(Hash, StableAndContentSensitive) {
  EXPECT_EQ(content_hash(""), "fnv1a64:cbf29ce484222325");
  EXPECT_NE(content_hash("a"), content_hash("b"));
}
