// The 'oxfric coarsegrain' command line.
#include <sys/wait.h>

#include <cstdlib>

#include "oxfric/coarsegrain/cli.hpp"
#include "oxfric/coarsegrain/params.hpp"
#include "oxfric/common/errors.hpp"
#include "oxfric/common/log.hpp"
#include "test_util.hpp"

using namespace oxfric;
using namespace oxfric::coarsegrain;
using namespace cgtest;

namespace {
// Keep the test output readable: the stage logs its inputs and results at info level.
const bool kQuiet = (oxfric::set_log_level(oxfric::LogLevel::quiet), true);

void parse(std::vector<std::string> args) {
  CLI::App app{"oxfric"};
  add_command(app);
  args.insert(args.begin(), "coarsegrain");
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  app.parse(args);
}

fs::path binary() { return fs::path(OXFRIC_BINARY_DIR) / "bin" / "oxfric"; }

int run_binary(const std::string& args, const fs::path& log) {
  std::string cmd = binary().string() + " " + args + " > " + log.string() + " 2>&1";
  int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
}  // namespace

TEST(coarsegrain_Cli, OneSystemWritesParamsYaml) {
  auto dir = temp_dir();
  std::string out = (dir / "A1000" / "params.yaml").string();
  parse({"--k", preset(), "--system", system_file("A1000"), "--out", out});
  Params p = read_params(out);
  EXPECT_EQ(p.system, "A1000");
  EXPECT_EQ(p.unit_convention, "codata");
  // no temporary files left beside it
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir / "A1000")) n += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(n, 1);
}

TEST(coarsegrain_Cli, AFolderOutGetsParamsYamlInside) {
  auto dir = temp_dir();
  parse({"--k", preset(), "--system", system_file("A1500"), "--out", (dir / "new").string() + "/"});
  EXPECT_EQ(read_params((dir / "new" / "params.yaml").string()).system, "A1500");
  parse({"--k", preset(), "--system", system_file("A3000"), "--out", dir.string()});
  EXPECT_EQ(read_params((dir / "params.yaml").string()).system, "A3000");
}

TEST(coarsegrain_Cli, UnitFactorPaperSwapsTheConventions) {
  auto dir = temp_dir();
  std::string out = (dir / "params.yaml").string();
  parse({"--k", preset(), "--system", system_file("F1000"), "--out", out, "--unit-factor", "paper"});
  Params p = read_params(out);
  EXPECT_EQ(p.unit_convention, "paper");
  EXPECT_NEAR(p.K_x.value, 13.40801e-3, 1e-12);  // Table 1's own number
  EXPECT_EQ(p.other_unit_convention, "codata");
}

TEST(coarsegrain_Cli, AllWritesTheSixSystemsAndTheTables) {
  auto dir = temp_dir();
  parse({"--k", preset(), "--all", "--systems", data("systems"), "--out", dir.string()});
  for (const char* n : {"A1000", "A1500", "A3000", "F1000", "F1500", "F3000"}) {
    Params p = read_params((dir / n / "params.yaml").string());
    EXPECT_EQ(p.system, n);
    EXPECT_EQ(p.formula, n[0] == 'A' ? "Al2O3" : "Fe2O3");
  }
  std::string t = read(dir / "tables.md");
  EXPECT_TRUE(contains(t, "K_x (CODATA 16.02177)")) << t;
  EXPECT_TRUE(contains(t, "K_x (paper 16.0)"));
  EXPECT_TRUE(contains(t, "| F1000 | 1000 | 1000 | 550 |"));
  EXPECT_TRUE(contains(t, "13.40801"));
}

TEST(coarsegrain_Cli, SystemAndAllAreExclusive) {
  auto dir = temp_dir();
  EXPECT_THROW(parse({"--k", preset(), "--all", "--system", system_file("A1000"), "--out",
                      dir.string()}),
               CLI::ParseError);
  EXPECT_THROW(parse({"--k", preset(), "--out", dir.string()}), CLI::ParseError);
  EXPECT_THROW(parse({"--system", system_file("A1000"), "--out", dir.string()}), CLI::ParseError);
  EXPECT_THROW(parse({"--k", preset(), "--system", system_file("A1000"), "--out",
                      (dir / "p.yaml").string(), "--unit-factor", "16"}),
               CLI::ParseError);
}

TEST(coarsegrain_Cli, HelpDescribesTheStage) {
  CLI::App app{"oxfric"};
  add_command(app);
  std::string help = app.get_subcommand("coarsegrain")->help();
  for (const char* s : {"--k", "--system", "--all", "--out", "--unit-factor", "probe.yaml",
                        "paper-k.yaml", "16.02176634", "16.0", "K_x = f k_x / n_x", "M_CG",
                        "params.yaml", "Exit status"})
    EXPECT_TRUE(contains(help, s)) << s << " not in:\n" << help;
}

TEST(coarsegrain_Cli, BinaryExitsWithStatus2OnBadInputAndWritesNothing) {
  if (!fs::exists(binary())) GTEST_SKIP() << binary() << " not built";
  auto dir = temp_dir();
  // Al2O3 constants for an Fe2O3 system.
  write(dir / "probe.yaml",
        "schema: oxfric/probe\nversion: 1\nmaterial: {name: alpha-Al2O3, formula: Al2O3, metal: Al}\n"
        "k_x: {value: 0.6, error: 0.01, unit: eV/A^2}\nk_y: {value: 1.2, error: 0.02, unit: eV/A^2}\n");
  fs::path out = dir / "out" / "params.yaml";
  int rc = run_binary("coarsegrain --k " + (dir / "probe.yaml").string() + " --system " +
                          system_file("F1000") + " --out " + out.string(),
                      dir / "log.txt");
  std::string log = read(dir / "log.txt");
  EXPECT_EQ(rc, 2) << log;
  EXPECT_TRUE(contains(log, "F1000.yaml")) << log;
  EXPECT_TRUE(contains(log, "key 'material'")) << log;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // And a good run exits 0.
  rc = run_binary("-q coarsegrain --k " + preset() + " --system " + system_file("A1000") +
                      " --out " + out.string(),
                  dir / "log.txt");
  EXPECT_EQ(rc, 0) << read(dir / "log.txt");
  EXPECT_TRUE(fs::exists(out));
}
