// Drives build/bin/oxfric probe as a user would: bad inputs must fail cleanly
// (exit 2, message naming file and key, no probe.yaml), a good one must honour
// the interface, and mpirun -np 2 must give the serial answer.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "probe_test_util.hpp"
#include "reference_minimum.hpp"

namespace fs = std::filesystem;
using oxfric::test::source_path;
using oxfric::test::tiny_scene;
using oxfric::test::write_text;

namespace {

const std::string kBinary = std::string(OXFRIC_BINARY_DIR) + "/bin/oxfric";

struct Result {
  int code;
  std::string output;
};

Result run(const std::string& args) {
  auto log = fs::temp_directory_path() / ("oxfric_cli_" + std::to_string(::getpid()) + ".log");
  const std::string cmd = kBinary + " " + args + " >" + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

const std::string corundum = source_path("data/crystals/corundum.cif");
const std::string clayff = source_path("data/forcefields/clayff.yaml");

void expect_clean_failure(const fs::path& dir, const std::string& scene_text,
                          const std::vector<std::string>& needles, const std::string& extra = "") {
  write_text(dir / "scene.yaml", scene_text);
  Result r = run("probe --scene " + (dir / "scene.yaml").string() + " --out " + (dir / "out").string() + extra);
  EXPECT_EQ(r.code, 2) << r.output;
  for (const auto& n : needles) EXPECT_NE(r.output.find(n), std::string::npos) << "missing '" << n << "' in:\n" << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "probe.yaml"));
}

}  // namespace

TEST(ProbeCli, HelpDescribesTheStage) {
  Result r = run("probe --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("--scene"), std::string::npos);
  EXPECT_NE(r.output.find("--forcefield"), std::string::npos);
}

TEST(ProbeCli, MissingCif) {
  auto d = oxfric::test::fresh_dir("cli");
  expect_clean_failure(d, tiny_scene((d / "nope.cif").string(), clayff), {"nope.cif", "does not exist"});
}

TEST(ProbeCli, MalformedCif) {
  auto d = oxfric::test::fresh_dir("cli");
  write_text(d / "bad.cif", "data_bad\n_cell_length_a 'oops\n");
  expect_clean_failure(d, tiny_scene((d / "bad.cif").string(), clayff), {"bad.cif", "malformed CIF"});
}

TEST(ProbeCli, UnknownSpecies) {
  auto d = oxfric::test::fresh_dir("cli");
  std::ifstream in(corundum);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string cif = ss.str();
  for (auto p = cif.find("Al1 Al"); p != std::string::npos; p = std::string::npos) cif.replace(p, 6, "Cr1 Cr");
  write_text(d / "cr.cif", cif);
  expect_clean_failure(d, tiny_scene((d / "cr.cif").string(), clayff), {"clayff.yaml", "species.Cr"});
}

TEST(ProbeCli, NonNeutralCell) {
  auto d = oxfric::test::fresh_dir("cli");
  std::ifstream in(clayff);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string ff = ss.str();
  ff.replace(ff.find("charge: 1.575"), 13, "charge: 1.600");
  write_text(d / "ff.yaml", ff);
  expect_clean_failure(d, tiny_scene(corundum, (d / "ff.yaml").string()), {"ff.yaml", "not neutral"});
}

TEST(ProbeCli, FieldWithoutTheCrystalsMetalIsRefused) {
  // Matsui 1994 has no Fe: a hematite run names the field and the species.
  auto d = oxfric::test::fresh_dir("cli");
  expect_clean_failure(d, tiny_scene(source_path("data/crystals/hematite.cif"),
                                     source_path("data/forcefields/matsui1994.yaml")),
                       {"matsui1994.yaml", "species.Fe", "Matsui1994"});
}

TEST(ProbeCli, NoMinimumInRange) {
  auto d = oxfric::test::fresh_dir("cli");
  // Past the well (first minimum near 0.56 A): the energy only rises across 0.8-1.5 A.
  expect_clean_failure(d, tiny_scene(corundum, clayff, "{start: 0.8, stop: 1.5, step: 0.01}"),
                       {"scene.yaml", "z_scan", "no minimum"});
}

TEST(ProbeCli, ZeroStep) {
  auto d = oxfric::test::fresh_dir("cli");
  expect_clean_failure(d, tiny_scene(corundum, clayff, "{start: 0.5, stop: 3.0, step: 0.0}"),
                       {"scene.yaml", "z_scan.step"});
}

TEST(ProbeCli, MalformedSceneYaml) {
  auto d = oxfric::test::fresh_dir("cli");
  expect_clean_failure(d, "schema: oxfric/probe-scene\nupper_cells: [1, 2\n", {"scene.yaml", "malformed YAML"});
}

TEST(ProbeCli, ForcefieldOverrideMissingFile) {
  auto d = oxfric::test::fresh_dir("cli");
  expect_clean_failure(d, tiny_scene(corundum, clayff), {"none.yaml", "does not exist"},
                       " --forcefield " + (d / "none.yaml").string());
}

namespace {
YAML::Node run_tiny(const fs::path& d, const std::string& launcher) {
  write_text(d / "scene.yaml", tiny_scene(corundum, clayff));
  const std::string cmd = launcher + kBinary + " probe --scene " + (d / "scene.yaml").string() +
                          " --out " + (d / "out").string() + " >" + (d / "log").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return YAML::LoadFile((d / "out" / "probe.yaml").string());
}
}  // namespace

TEST(ProbeCli, TinyRunWritesTheInterface) {
  auto d = oxfric::test::fresh_dir("cli");
  YAML::Node p = run_tiny(d, "");
  for (const char* key : {"z_min", "k_x", "k_y"}) {
    ASSERT_TRUE(p[key]) << key;
    EXPECT_TRUE(p[key]["value"].IsScalar());
    EXPECT_GE(p[key]["error"].as<double>(), 0.0);
    EXPECT_TRUE(p[key]["unit"].IsScalar());
  }
  EXPECT_EQ(p["k_x"]["unit"].as<std::string>(), "eV/A^2");
  EXPECT_EQ(p["z_min"]["unit"].as<std::string>(), "A");
  EXPECT_EQ(p["schema"].as<std::string>(), "oxfric/probe");
  EXPECT_EQ(p["material"]["formula"].as<std::string>(), "Al2O3");
  // z_min against the direct pair sum's first minimum (0.5636 A; the grid point 0.56 is 0.18
  // step below it, so an unrefined or wrongly refined minimum is >= 0.0036 A off)
  EXPECT_NEAR(p["z_min"]["value"].as<double>(),
              oxfric::test::direct_sum_first_minimum((d / "scene.yaml").string()), 1e-3);
  EXPECT_TRUE(fs::exists(d / "out" / "curves.csv"));
  EXPECT_TRUE(fs::exists(d / "out" / "curves.h5"));
  EXPECT_TRUE(p["paper_reference"]["k_x"]);
  // no temporary files left behind
  for (auto& e : fs::directory_iterator(d / "out"))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(ProbeCli, ANewOxideNeedsOnlyACifAndAForceFieldEntry) {
  auto d = oxfric::test::fresh_dir("cli");
  write_text(d / "scene.yaml", tiny_scene(source_path("tests/probe/data/eskolaite.cif"),
                                          source_path("tests/probe/data/clayff-plus-cr.yaml")));
  const std::string cmd = kBinary + " -q probe --scene " + (d / "scene.yaml").string() + " --out " +
                          (d / "out").string() + " 2>" + (d / "log").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  YAML::Node p = YAML::LoadFile((d / "out" / "probe.yaml").string());
  EXPECT_EQ(p["material"]["formula"].as<std::string>(), "Cr2O3");
  EXPECT_GT(p["k_x"]["value"].as<double>(), 0);
  EXPECT_EQ(p["paper_reference"]["note"].as<std::string>(), "no published value for Cr2O3");
}

// Golden regression values for the tiny scene (tests/probe/golden/probe-tiny.yaml).
// Regenerate, after a deliberate change, with OXFRIC_REGENERATE_GOLDEN=1; never by hand.
TEST(ProbeCli, TinyRunMatchesGoldenReference) {
  auto d = oxfric::test::fresh_dir("cli");
  YAML::Node p = run_tiny(d, "");
  const std::string golden = source_path("tests/probe/golden/probe-tiny.yaml");
  const char* keys[] = {"z_min", "k_x", "k_y", "k_z", "E_min"};
  if (const char* regen = std::getenv("OXFRIC_REGENERATE_GOLDEN"); regen && std::string(regen) == "1") {
    YAML::Emitter o;
    o.SetDoublePrecision(12);
    o << YAML::Comment("Generated by test_probe_cli with OXFRIC_REGENERATE_GOLDEN=1; do not edit.");
    o << YAML::BeginMap << YAML::Key << "relative_tolerance" << YAML::Value << 1e-6;
    for (const char* k : keys) o << YAML::Key << k << YAML::Value << p[k]["value"].as<double>();
    o << YAML::EndMap;
    std::ofstream(golden) << o.c_str() << "\n";
    GTEST_SKIP() << "regenerated " << golden;
  }
  YAML::Node g = YAML::LoadFile(golden);
  const double tol = g["relative_tolerance"].as<double>();
  for (const char* k : keys) {
    const double want = g[k].as<double>(), got = p[k]["value"].as<double>();
    EXPECT_NEAR(got, want, tol * std::abs(want)) << k;
  }
}

TEST(ProbeCli, MpirunTwoRanksGivesTheSerialAnswer) {
  // Open MPI is a dependency (openmpi-bin, 'make deps'): without mpirun this fails, never skips.
  // --allow-run-as-root: CI and containers run as root, which Open MPI refuses by default.
  ASSERT_EQ(std::system("command -v mpirun >/dev/null 2>&1"), 0)
      << "mpirun not found: install Open MPI (openmpi-bin, 'make deps')";
  auto d1 = oxfric::test::fresh_dir("cli1");
  auto d2 = oxfric::test::fresh_dir("cli2");
  YAML::Node serial = run_tiny(d1, "");
  YAML::Node mpi = run_tiny(d2, "mpirun --allow-run-as-root --oversubscribe -np 2 ");
  EXPECT_EQ(mpi["lammps"]["mpi_ranks"].as<int>(), 2);
  for (const char* key : {"z_min", "k_x", "k_y"}) {
    const double a = serial[key]["value"].as<double>(), b = mpi[key]["value"].as<double>();
    EXPECT_NEAR(a, b, 1e-7 * std::abs(a)) << key;
  }
}
