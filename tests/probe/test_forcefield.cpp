#include <gtest/gtest.h>

#include <cmath>

#include "oxfric/common/errors.hpp"
#include "oxfric/probe/forcefield.hpp"
#include "oxfric/probe/scene.hpp"
#include "probe_test_util.hpp"

using namespace oxfric;
using namespace oxfric::probe;
using oxfric::test::source_path;

TEST(ForceField, ClayffConvertedToMetalUnits) {
  ForceField ff = read_forcefield(source_path("data/forcefields/clayff.yaml"));
  const Species& o = ff.species_for("O", "test");
  EXPECT_NEAR(o.sigma_A, 3.16554, 1e-5);              // R0 / 2^(1/6)
  EXPECT_NEAR(o.epsilon_eV, 0.1554 * 0.0433641, 1e-8);
  EXPECT_NEAR(ff.species_for("Al", "t").sigma_A, 4.27124, 1e-5);
  EXPECT_NEAR(ff.species_for("Fe", "t").sigma_A, 4.90618, 1e-5);
  // Lorentz-Berthelot: arithmetic sigma, geometric epsilon.
  const Species& al = ff.species_for("Al", "t");
  EXPECT_NEAR(ff.sigma_ij(o, al), 0.5 * (3.16554 + 4.27124), 1e-5);
  EXPECT_NEAR(ff.epsilon_ij(o, al), std::sqrt(o.epsilon_eV * al.epsilon_eV), 1e-15);
  EXPECT_EQ(ff.interaction.coulomb, CoulombMethod::dsf);
}

TEST(ForceField, MissingSpeciesIsAnError) {
  ForceField ff = read_forcefield(source_path("data/forcefields/clayff.yaml"));
  try {
    ff.species_for("Cr", "crystal x.cif");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "species.Cr");
    EXPECT_NE(std::string(e.what()).find("clayff.yaml"), std::string::npos);
  }
}

TEST(ForceField, BadValuesNameTheKey) {
  auto dir = oxfric::test::fresh_dir("ff");
  const std::string head =
      "schema: oxfric/forcefield\nversion: 1\nname: t\nsource: s\nunits: {charge: e, epsilon: eV, "
      "distance: A}\n";
  auto expect_key = [&](const std::string& body, const std::string& key) {
    auto p = dir / "f.yaml";
    oxfric::test::write_text(p, head + body);
    try {
      read_forcefield(p.string());
      FAIL() << body;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  const std::string inter = "interaction: {lj_cutoff: 10, coulomb: {method: dsf, cutoff: 10, alpha: 0.2}}\n";
  expect_key("species: {O: {charge: -1, epsilon: 0.1, sigma: -3}}\n" + inter, "species.O.sigma");
  expect_key("species: {O: {charge: -1, epsilon: 0.1}}\n" + inter, "species.O.sigma");
  expect_key("species: {O: {charge: -1, epsilon: 0.1, sigma: 3}}\ninteraction: {lj_cutoff: 0, coulomb: {method: dsf, cutoff: 10, alpha: 0.2}}\n",
             "interaction.lj_cutoff");
  expect_key("species: {O: {charge: -1, epsilon: 0.1, sigma: 3}}\ninteraction: {lj_cutoff: 9, coulomb: {method: ewald9, cutoff: 10}}\n",
             "interaction.coulomb.method");
  expect_key("species: {O: {charge: -1, epsilon: 0.1, sigma: 3, chargee: 2}}\n" + inter, "species.O.chargee");
}

TEST(Scene, ShippedScenesParse) {
  for (const char* s : {"data/scenes/probe-small.yaml", "data/scenes/probe-paper.yaml"}) {
    ProbeScene sc = read_probe_scene(source_path(s));
    EXPECT_GT(sc.z_scan.points(), 100) << s;
    EXPECT_DOUBLE_EQ(sc.z_scan.step, 0.01) << s;       // the paper's z step
    EXPECT_DOUBLE_EQ(sc.lateral_step, 0.02) << s;      // the paper's x/y step
  }
  ProbeScene paper = read_probe_scene(source_path("data/scenes/probe-paper.yaml"));
  // The paper's Fig. 1: upper object 6000 atoms, lower 384000 atoms (60 atoms per cell).
  EXPECT_EQ(60 * paper.upper_cells[0] * paper.upper_cells[1] * paper.upper_cells[2], 6000);
  EXPECT_EQ(60 * paper.lower_cells[0] * paper.lower_cells[1] * paper.lower_cells[2], 384000);
}

TEST(Scene, ZeroStepAndBadRangesRefused) {
  auto dir = oxfric::test::fresh_dir("scene");
  auto expect_key = [&](const std::string& text, const std::string& key) {
    auto p = dir / "s.yaml";
    oxfric::test::write_text(p, text);
    try {
      read_probe_scene(p.string());
      FAIL() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
    }
  };
  using oxfric::test::tiny_scene;
  expect_key(tiny_scene("a.cif", "f.yaml", "{start: 0.5, stop: 3.0, step: 0}"), "z_scan.step");
  expect_key(tiny_scene("a.cif", "f.yaml", "{start: 3.0, stop: 0.5, step: 0.01}"), "z_scan.stop");
  expect_key(tiny_scene("a.cif", "f.yaml", "{start: -1, stop: 3, step: 0.01}"), "z_scan.start");
  expect_key(tiny_scene("a.cif", "f.yaml", "{start: 0.5, stop: 3.0, step: 0.01}", "bogus: 1\n"), "bogus");
}
