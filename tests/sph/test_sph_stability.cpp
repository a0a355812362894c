// Stiff and extreme cases: each either runs stably (no NaN, speeds bounded by the guard) or
// fails cleanly with its message; the tests assert which. Also the output interface.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "oxfric/common/errors.hpp"
#include "oxfric/common/yaml_reader.hpp"
#include "sph_test_util.hpp"

using namespace oxfric::sph;
namespace fs = std::filesystem;

namespace {

std::string out_dir(const std::string& name) {
  fs::path d = fs::path(OXFRIC_BINARY_DIR) / "test-out" / "sph" / name;
  fs::remove_all(d);
  return d.string();
}

// A short run: settle 0.2 um, then two lattice periods.
Scene short_scene() {
  Scene s = sphtest::quiet_scene();
  s.settle_distance = 0.2e-6;
  s.slide_distance = 1.5e-6;
  return s;
}

oxfric::coarsegrain::Params small_params(const std::string& sys = "A3000") {
  return reference_params_small(sys, 5, 9, 4);
}

RunResult run_ok(const oxfric::coarsegrain::Params& p, const Scene& s, const std::string& name) {
  RunResult r = run_friction(p, s, out_dir(name));
  EXPECT_TRUE(std::isfinite(r.friction.mean)) << name;
  EXPECT_TRUE(std::isfinite(r.normal.mean)) << name;
  EXPECT_GT(r.steps, 0) << name;
  return r;
}

}  // namespace

TEST(SphStability, DefaultSmallSystemRunsAndWritesSummary) {
  Scene s = short_scene();
  const std::string dir = out_dir("default");
  RunResult r = run_friction(small_params(), s, dir);
  EXPECT_EQ(r.status, "completed");
  EXPECT_EQ(r.sub_steps, 2);  // A3000: stable ~55 ps -> two 50 ps steps per 100 ps output
  oxfric::YamlFile f = oxfric::load_yaml_file(dir + "/summary.yaml");
  for (const char* key : {"friction_force", "normal_force", "friction_coefficient"}) {
    ASSERT_TRUE(f.root[key]) << key;
    for (const char* sub : {"value", "error", "rms", "peak", "unit"})
      EXPECT_TRUE(f.root[key][sub]) << key << "." << sub;
  }
  EXPECT_TRUE(f.root["friction_coefficient"]["ratio_of_means"]);
  EXPECT_DOUBLE_EQ(f.root["kz_over_kx"].as<double>(), 0.05);
  EXPECT_EQ(f.root["sliding_direction"].as<std::string>(), "x");
  EXPECT_GT(f.root["steps"].as<long>(), 0);
  EXPECT_EQ(f.root["sub_steps"].as<long>(), 2);
  EXPECT_TRUE(f.root["wall_time"]["value"]);
  EXPECT_TRUE(f.root["stable_time_step"]["value"]);
  EXPECT_TRUE(f.root["parameters"]["h_factor"]);
  std::ifstream csv(dir + "/series.csv");
  std::string l1, l2;
  std::getline(csv, l1);
  std::getline(csv, l2);
  EXPECT_NE(l2.find("friction_force[N]"), std::string::npos);
  EXPECT_NE(l2.find("distance[m]"), std::string::npos);
}

TEST(SphStability, SlidingAlongY) {
  Scene s = short_scene();
  s.sliding_direction = "y";
  RunResult r = run_ok(small_params(), s, "slide-y");
  EXPECT_EQ(r.status, "completed");
}

TEST(SphStability, StiffSpringsTimesThousand) {
  auto p = small_params();
  p.K.value *= 1000;  // PT spring x 1000
  Scene s = short_scene();
  s.kz_over_kx = 0.05 * 1000;  // K_z x 1000
  RunResult r = run_ok(p, s, "stiff");
  std::printf("K, K_z x 1000: stable step %.3g s (%s), omega_max %.3g 1/s, %ld sub-steps\n",
              r.stable.dt, r.stable.limit.c_str(), r.stable.omega_max, r.sub_steps);
  EXPECT_GT(r.stable.omega_max, 0);
}

TEST(SphStability, KzOverKxZeroAndOne) {
  for (double kz : {0.0, 1.0}) {
    Scene s = short_scene();
    s.kz_over_kx = kz;
    run_ok(small_params(), s, kz == 0 ? "kz0" : "kz1");
  }
}

TEST(SphStability, FinestSystemSpacing) {
  Scene s = short_scene();
  s.slide_distance = 0.5e-6;
  RunResult r = run_ok(reference_params_small("A1000", 6, 11, 4), s, "finest");
  std::printf("A1000 spacing: stable step %.3g s, %ld sub-steps\n", r.stable.dt, r.sub_steps);
}

TEST(SphStability, StepAtTheLimitRunsJustPastIsRefused) {
  Scene s = short_scene();
  s.slide_distance = 0.3e-6;
  RunSetup st = sphtest::small_setup(s);
  Solver probe(std::move(st.system), st.model);
  probe.initialise();
  const double limit = probe.stable_step().dt;
  s.time_step_policy = "refuse";
  s.time_step = limit * (1 - 1e-9);
  s.settle_distance = 0.0;
  s.velocity = 100.0;
  RunResult r = run_ok(small_params(), s, "at-limit");
  EXPECT_EQ(r.sub_steps, 1);
  s.time_step = limit * 1.05;
  try {
    run_friction(small_params(), s, out_dir("past-limit"));
    FAIL() << "a step past the limit was accepted";
  } catch (const oxfric::InputError& e) {
    EXPECT_EQ(e.key(), "time_step");
    EXPECT_NE(std::string(e.what()).find("stable step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CFL"), std::string::npos) << e.what();
  }
}

TEST(SphStability, BlowUpIsCaughtWithStepParticleBodyAndState) {
  // cfl = 2 lets the solver take a step far past the real limit: the guard must stop it.
  Scene s = short_scene();
  s.cfl = 2.0;
  const std::string dir = out_dir("blowup");
  try {
    run_friction(small_params(), s, dir);
    FAIL() << "an unstable step ran to the end";
  } catch (const oxfric::RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step "), std::string::npos) << m;
    EXPECT_TRUE(m.find("slider particle") != std::string::npos ||
                m.find("substrate particle") != std::string::npos)
        << m;
    std::printf("blow-up message: %s\n", m.c_str());
  }
  EXPECT_TRUE(fs::exists(dir + "/last_good_state.csv"));
  EXPECT_TRUE(fs::exists(dir + "/series.csv"));
  EXPECT_FALSE(fs::exists(dir + "/summary.yaml"));
}

TEST(SphStability, ParticlesAtNearZeroDistance) {
  Scene s = sphtest::quiet_scene();
  RunSetup st = sphtest::small_setup(s);
  Solver sv(std::move(st.system), st.model);
  auto& p = sv.system().p;
  // (a) two particles of one body almost on top of each other: the kernel gradient -> 0
  const auto& sl = sv.system().bodies[0];
  std::size_t a = sl.begin, b = sl.begin + 1;
  p.cur.x[b] = p.cur.x[a] + 1e-6 * st.h;
  p.cur.y[b] = p.cur.y[a];
  p.cur.z[b] = p.cur.z[a];
  // (b) a slider contact particle exactly on a substrate contact particle: r = 0
  const std::uint32_t ci = sv.system().bodies[0].contact[3];
  const std::uint32_t cj = sv.system().bodies[1].contact[10];
  p.cur.x[ci] = p.cur.x[cj];
  p.cur.y[ci] = p.cur.y[cj];
  p.cur.z[ci] = p.cur.z[cj];
  sv.initialise();
  const double dt = sv.stable_step().dt;
  for (int k = 0; k < 300; ++k) ASSERT_NO_THROW(sv.step(dt));
  EXPECT_GT(sv.counters().clamps, 0);  // the r = 0 interface pair got a +z direction
  for (std::size_t i = 0; i < p.size(); ++i) ASSERT_TRUE(std::isfinite(p.cur.z[i]));
}

TEST(SphStability, EmptyContactIsRefused) {
  Scene s = short_scene();
  s.h_factor = 0.4;  // h = 0.57 um < gap 0.71 um
  try {
    run_friction(small_params(), s, out_dir("empty"));
    FAIL();
  } catch (const oxfric::InputError& e) {
    EXPECT_EQ(e.key(), "h_factor");
    EXPECT_NE(std::string(e.what()).find("never act"), std::string::npos) << e.what();
  }
}

TEST(SphStability, RunsFromAParamsFileWrittenByCoarsegrain) {
  // The params.yaml contract: write with the coarsegrain writer, read back, run.
  const std::string dir = out_dir("params-file");
  fs::create_directories(dir);
  const std::string path = dir + "/params.yaml";
  oxfric::coarsegrain::write_params(small_params(), path);
  const oxfric::coarsegrain::Params p = oxfric::coarsegrain::read_params(path);
  EXPECT_EQ(p.slider.N_x, 5);
  EXPECT_NEAR(p.initial_gap, small_params().initial_gap, 1e-15);
  RunResult r = run_ok(p, short_scene(), "params-file/run");
  EXPECT_EQ(r.status, "completed");
}
