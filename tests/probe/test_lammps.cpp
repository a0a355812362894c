// LAMMPS (in-process, library API) against our own direct pair sum, and the
// probe's numerical pitfalls (stale energies, trimming, PPPM exclusions).
#include <gtest/gtest.h>

#include <cmath>

#include "oxfric/common/errors.hpp"
#include "oxfric/probe/crystal.hpp"
#include "oxfric/probe/forcefield.hpp"
#include "oxfric/probe/lammps_engine.hpp"
#include "oxfric/probe/pair_energy.hpp"
#include "oxfric/probe/probe.hpp"
#include "oxfric/probe/scene.hpp"
#include "oxfric/probe/slabs.hpp"
#include "probe_test_util.hpp"

using namespace oxfric;
using namespace oxfric::probe;
using oxfric::test::source_path;

namespace {

struct Tiny {
  Crystal crystal;
  ForceField ff;
  ProbeScene scene;
};

Tiny tiny(const std::string& interaction_yaml) {
  auto dir = oxfric::test::fresh_dir("lmp");
  auto scene_path = dir / "scene.yaml";
  std::string text = oxfric::test::tiny_scene(source_path("data/crystals/corundum.cif"),
                                              source_path("data/forcefields/clayff.yaml"));
  // replace the interaction line
  auto pos = text.find("interaction:");
  text = text.substr(0, pos) + "interaction: " + interaction_yaml + "\n";
  oxfric::test::write_text(scene_path, text);
  Tiny t{read_crystal(source_path("data/crystals/corundum.cif")),
         read_forcefield(source_path("data/forcefields/clayff.yaml")),
         read_probe_scene(scene_path.string())};
  return t;
}

Interaction interaction_of(const Tiny& t) {
  return read_interaction(*t.scene.interaction_override, &t.ff.interaction);
}

SlabSystem slabs(const Tiny& t, double trim) {
  SlabOptions o;
  o.reference_gap = 1.0;
  o.max_gap = 3.0;
  o.lateral_reach = 0.5;
  o.trim_cutoff = trim;
  return build_slabs(t.crystal, t.ff, t.scene, o);
}

EngineOptions engine_options(bool exclude = true) {
  EngineOptions e;
  e.log_path = (oxfric::test::fresh_dir("lmplog") / "lammps.log").string();
  e.exclude_intra = exclude;
  return e;
}

}  // namespace

TEST(LammpsProbe, CutoffCoulombPlusLjMatchesDirectSumTo1e8) {
  Tiny t = tiny("{lj_cutoff: 8.0, coulomb: {method: cut, cutoff: 8.0}}");
  const Interaction in = interaction_of(t);
  SlabSystem s = slabs(t, 0);
  LammpsEnergy lmp(s, t.ff, in, engine_options());
  const double C = lmp.coulomb_constant();
  EXPECT_NEAR(C, 14.399645, 1e-6);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.13, -0.07, 0.4),
                                   Eigen::Vector3d(-0.31, 0.22, 1.1)}) {
    const double e_lmp = lmp.energy_at(d);
    const double e_gg = lmp.group_group_energy();
    const PairEnergy e_own = direct_interaction_energy(s, t.ff, in, C, d);
    ASSERT_GT(std::abs(e_own.total()), 1e-3);
    EXPECT_NEAR(e_lmp, e_own.total(), 1e-8 * std::abs(e_own.total())) << "d = " << d.transpose();
    EXPECT_NEAR(e_gg, e_own.total(), 1e-8 * std::abs(e_own.total()));
  }
}

TEST(LammpsProbe, DampedShiftedForceMatchesDirectSum) {
  // LAMMPS evaluates erfc in lj/cut/coul/dsf with the Abramowitz-Stegun 7.1.26
  // polynomial (|error| < 1.5e-7 of the erfc term), so agreement is to ~1e-6.
  Tiny t = tiny("{lj_cutoff: 8.0, coulomb: {method: dsf, cutoff: 8.0, alpha: 0.2}}");
  const Interaction in = interaction_of(t);
  SlabSystem s = slabs(t, 0);
  LammpsEnergy lmp(s, t.ff, in, engine_options());
  const Eigen::Vector3d d(0.05, 0.11, 0.3);
  const double e_lmp = lmp.energy_at(d);
  const PairEnergy e_own = direct_interaction_energy(s, t.ff, in, lmp.coulomb_constant(), d);
  EXPECT_NEAR(e_lmp, e_own.total(), 1e-5 * std::abs(e_own.total()) + 1e-6);
}

TEST(LammpsProbe, NoStaleEnergyWhenMovingBackAndForth) {
  Tiny t = tiny("{lj_cutoff: 8.0, coulomb: {method: dsf, cutoff: 8.0, alpha: 0.2}}");
  SlabSystem s = slabs(t, 0);
  LammpsEnergy lmp(s, t.ff, interaction_of(t), engine_options());
  const Eigen::Vector3d a(0, 0, 0.2), b(0.3, 0, 0.2);
  const double ea = lmp.energy_at(a);
  const double eb = lmp.energy_at(b);
  EXPECT_GT(std::abs(ea - eb), 1e-6);  // the two points differ...
  const double ea2 = lmp.energy_at(a);
  EXPECT_NEAR(ea2, ea, 1e-9 * std::abs(ea));  // ...and going back gives the first energy again
  // a scan of equal steps (one fix reused) equals the direct sum at every point
  const Interaction in = interaction_of(t);
  for (int i = 1; i <= 5; ++i) {
    const Eigen::Vector3d d = a + Eigen::Vector3d(0.02 * i, 0, 0);
    const double e = lmp.energy_at(d);
    const double own = direct_interaction_energy(s, t.ff, in, lmp.coulomb_constant(), d).total();
    EXPECT_NEAR(e, own, 1e-5 * std::abs(own) + 1e-6);
  }
}

TEST(LammpsProbe, TrimmingTheLowerSlabChangesNothing) {
  Tiny t = tiny("{lj_cutoff: 6.0, coulomb: {method: dsf, cutoff: 6.0, alpha: 0.25}}");
  t.scene.lower_cells = {6, 4, 2};
  const Interaction in = interaction_of(t);
  SlabSystem full = slabs(t, 0), trimmed = slabs(t, in.max_cutoff() + 0.01);
  ASSERT_LT(trimmed.lower_atoms, full.lower_atoms);
  LammpsEnergy a(full, t.ff, in, engine_options());
  const Eigen::Vector3d d(0.4, -0.3, 0.0);
  const double e_full = a.energy_at(d);
  LammpsEnergy b(trimmed, t.ff, in, engine_options());
  const double e_trim = b.energy_at(d);
  EXPECT_NEAR(e_trim, e_full, 1e-9 * std::abs(e_full));
}

TEST(LammpsProbe, PppmWithIntraSlabExclusionsIsRefused) {
  Tiny t = tiny("{lj_cutoff: 8.0, coulomb: {method: pppm, cutoff: 8.0, accuracy: 1.0e-4}}");
  SlabSystem s = slabs(t, 0);
  EXPECT_THROW(LammpsEnergy(s, t.ff, interaction_of(t), engine_options(true)), RunError);
}

// PPPM and DSF against an Ewald reference: test_references.cpp.
