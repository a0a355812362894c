#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "oxfric/common/atomic_file.hpp"
#include "oxfric/common/errors.hpp"
#include "oxfric/common/hash.hpp"
#include "oxfric/common/run_info.hpp"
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

TEST(RunInfo, RecordedInputSplitsBackIntoPathAndHash) {
  const fs::path d = temp_dir();
  const fs::path f = d / "in (1).yaml";  // a path that itself holds " (" and ")"
  write(f, "x: 1\n");
  RunInfo info("test");
  info.add_input("scene", f.string());
  const auto [path, hash] = split_recorded_input(info.inputs.at(0).second);
  EXPECT_EQ(path, f.string());
  EXPECT_EQ(hash, file_hash(f.string()));
  EXPECT_EQ(split_recorded_input("no hash here"), std::make_pair(std::string("no hash here"), std::string()));
  EXPECT_EQ(split_recorded_input(""), std::make_pair(std::string(), std::string()));
  fs::remove_all(d);
}

namespace {
InputError load_error(const std::string& path) {
  try {
    load_yaml_file(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " loaded without an error";
  return InputError("", "", "");
}
}  // namespace

TEST(StrictYaml, DuplicateKeyNamesTheKeyAndBothLines) {
  auto d = temp_dir();
  // yaml-cpp alone keeps the first value: the reader must refuse instead.
  write(d / "dup.yaml", "a: 1\nb: 2\na: 3\n");
  ASSERT_EQ(YAML::LoadFile((d / "dup.yaml").string())["a"].as<int>(), 1);
  InputError e = load_error((d / "dup.yaml").string());
  EXPECT_EQ(e.key(), "a");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("lines 1 and 3"), std::string::npos) << e.what();
  write(d / "nested.yaml", "outer:\n  x: 1\n  list:\n    - {p: 1, p: 2}\n");
  e = load_error((d / "nested.yaml").string());
  EXPECT_EQ(e.key(), "outer.list[0].p") << e.what();
  EXPECT_EQ(e.line(), 4);
}

TEST(StrictYaml, FolderMissingAndUnreadableSaySo) {
  auto d = temp_dir();
  EXPECT_NE(std::string(load_error(d.string()).what()).find("is a directory, not a file"),
            std::string::npos);
  EXPECT_NE(std::string(load_error((d / "none.yaml").string()).what()).find("does not exist"),
            std::string::npos);
  write(d / "secret.yaml", "a: 1\n");
  fs::permissions(d / "secret.yaml", fs::perms::none);
  if (::geteuid() != 0) {  // root reads anything
    EXPECT_NE(std::string(load_error((d / "secret.yaml").string()).what()).find("not readable"),
              std::string::npos);
  }
  fs::permissions(d / "secret.yaml", fs::perms::owner_all);
}

TEST(StrictYaml, ReaderErrorsGiveTheLine) {
  auto d = temp_dir();
  write(d / "s.yaml", "a: 1\n\nouter:\n  k: -1\n");
  auto f = load_yaml_file((d / "s.yaml").string());
  try {
    Reader::root(f).map("outer").positive("k");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.yaml, line 4: key 'outer.k'"), std::string::npos)
        << e.what();
  }
}

TEST(StrictYaml, AliasBombNestingAndComplexKeysAreRefused) {
  auto d = temp_dir();
  // nine levels of ten aliases each: 1e9 nodes when walked, from a few hundred bytes
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) bomb += (j ? ", *a" : "*a") + std::to_string(i - 1);
    bomb += "]\n";
  }
  write(d / "bomb.yaml", bomb);
  EXPECT_NE(std::string(load_error((d / "bomb.yaml").string()).what()).find("aliases"),
            std::string::npos);
  std::string deep = "a: ";
  for (int i = 0; i < 300; ++i) deep += "[";
  for (int i = 0; i < 300; ++i) deep += "]";
  write(d / "deep.yaml", deep + "\n");
  (void)load_error((d / "deep.yaml").string());
  write(d / "key.yaml", "? [1, 2]\n: 3\n");
  EXPECT_NE(std::string(load_error((d / "key.yaml").string()).what()).find("plain name"),
            std::string::npos);
}

TEST(Errors, OutputFolderChecks) {
  auto d = temp_dir();
  write(d / "file", "x");
  EXPECT_NO_THROW(require_output_folder((d / "new" / "deeper").string(), "--out"));
  EXPECT_NO_THROW(require_output_folder(d.string(), "--out"));
  try {
    require_output_folder((d / "file").string(), "--out");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--out");
    EXPECT_NE(std::string(e.what()).find("is a file, not a folder"), std::string::npos);
  }
  EXPECT_THROW(require_output_folder((d / "file" / "sub").string(), "--out"), InputError);
}

TEST(Errors, LauncherRanksFromTheEnvironment) {
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  ::unsetenv("PMI_SIZE");
  const int before = launcher_ranks();
  ::setenv("PMI_SIZE", "3", 1);
  EXPECT_EQ(launcher_ranks(), 3);
  EXPECT_THROW(refuse_mpi_launch("sph"), InputError);
  ::unsetenv("PMI_SIZE");
  EXPECT_EQ(launcher_ranks(), before);
}
