// Every short-range form against an independent direct pair sum (LAMMPS hybrid/overlay
// sub-styles vs pair_energy.cpp), per Coulomb treatment; the published fields' numbers;
// Buckingham's collapse; the 2-D scan's isotropy at a three-fold site.
#include <gtest/gtest.h>

#include <cmath>

#include "oxfric/common/errors.hpp"
#include "oxfric/common/format.hpp"
#include "oxfric/common/units.hpp"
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

const std::string kHead =
    "schema: oxfric/forcefield\nversion: 2\nname: test\nsource: test\n"
    "units: {charge: e, energy: eV, distance: A}\n";
const std::string kInter = "interaction: {short_range_cutoff: 8.0, coulomb: {method: cut, cutoff: 8.0}}\n";

std::string write_ff(const std::string& body) {
  auto d = oxfric::test::fresh_dir("ff");
  auto p = d / "ff.yaml";
  oxfric::test::write_text(p, kHead + body + kInter);
  return p.string();
}

struct Slabs {
  Crystal crystal;
  ForceField ff;
  ProbeScene scene;
  SlabSystem slabs;
};

Slabs setup(const std::string& ff_path, const std::string& cif = "data/crystals/corundum.cif") {
  auto dir = oxfric::test::fresh_dir("pf");
  auto scene_path = dir / "scene.yaml";
  oxfric::test::write_text(scene_path, oxfric::test::tiny_scene(source_path(cif), ff_path));
  Slabs s{read_crystal(source_path(cif)), read_forcefield(ff_path), read_probe_scene(scene_path.string()), {}};
  SlabOptions o;
  o.reference_gap = 1.0;
  o.max_gap = 3.0;
  o.lateral_reach = 0.5;
  s.slabs = build_slabs(s.crystal, s.ff, s.scene, o);
  return s;
}

EngineOptions engine_options() {
  EngineOptions e;
  e.log_path = (oxfric::test::fresh_dir("pflog") / "lammps.log").string();
  return e;
}

Interaction with_coulomb(const Interaction& base, CoulombMethod m) {
  Interaction in = base;
  in.coulomb = m;
  in.dsf_alpha_per_A = 0.2;
  return in;
}

// LAMMPS against the direct sum at three displacements; tolerance relative to |E|.
void expect_matches_direct_sum(const Slabs& s, const Interaction& in, double rel) {
  LammpsEnergy lmp(s.slabs, s.ff, in, engine_options());
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.13, -0.07, 0.4),
                                   Eigen::Vector3d(-0.31, 0.22, 1.1)}) {
    const double e_lmp = lmp.energy_at(d);
    const PairEnergy own = direct_interaction_energy(s.slabs, s.ff, in, lmp.coulomb_constant(), d);
    ASSERT_GT(std::abs(own.lj), 1e-3) << "the short-range part must matter for the test to bite";
    EXPECT_NEAR(e_lmp, own.total(), rel * std::abs(own.total()) + 1e-7)
        << to_string(in.coulomb) << " d = " << d.transpose();
  }
}

}  // namespace

// --- the published fields as read -----------------------------------------------------

TEST(PairForms, PedoneTableValuesInMetalUnits) {
  ForceField ff = read_forcefield(source_path("data/forcefields/pedone2006.yaml"));
  EXPECT_EQ(ff.version, 2);
  EXPECT_DOUBLE_EQ(ff.species_for("O", "t").charge_e, -1.2);
  EXPECT_DOUBLE_EQ(ff.species_for("Fe", "t").charge_e, 1.8);
  auto t = ff.terms("O", "Al");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0]->form, PairForm::morse_r12);
  EXPECT_DOUBLE_EQ(t[0]->D_eV, 0.361581);
  EXPECT_DOUBLE_EQ(t[0]->alpha_per_A, 1.900442);
  EXPECT_DOUBLE_EQ(t[0]->r0_A, 2.164818);
  EXPECT_DOUBLE_EQ(t[0]->C12_eVA12, 0.9);
  // Morse well: E(r0) = -D + C/r0^12
  EXPECT_NEAR(t[0]->energy(2.164818), -0.361581 + 0.9 / std::pow(2.164818, 12), 1e-12);
  EXPECT_TRUE(ff.terms("Al", "Fe").empty());  // cation-cation: Coulomb only
  EXPECT_TRUE(ff.collapses(units::coulomb_eV_A).empty());
}

TEST(PairForms, MatsuiCombiningRuleGivesBornMayerHuggins) {
  ForceField ff = read_forcefield(source_path("data/forcefields/matsui1994.yaml"));
  auto t = ff.terms("Al", "O");
  ASSERT_EQ(t.size(), 1u);
  const double kJ = units::kcal_per_mol_in_eV / 4.184;
  EXPECT_NEAR(t[0]->rho_A, 0.034 + 0.138, 1e-14);
  EXPECT_NEAR(t[0]->sigma_A, 0.7852 + 1.8215, 1e-14);
  EXPECT_NEAR(t[0]->A_eV, 4.184 * 0.172 * kJ, 1e-14);
  EXPECT_NEAR(t[0]->C_eVA6, 36.82 * 90.61 * kJ, 1e-10);
  EXPECT_EQ(ff.terms("Al", "Al").size(), 1u);  // every pair, cation-cation included
  EXPECT_EQ(ff.terms("O", "O").size(), 1u);
  // Neutral corundum cell: 12 Al + 18 O
  EXPECT_NEAR(12 * ff.species_for("Al", "t").charge_e + 18 * ff.species_for("O", "t").charge_e, 0, 1e-12);
}

TEST(PairForms, SpeciesTheFieldDoesNotCoverIsRefusedNamingFieldAndSpecies) {
  ForceField ff = read_forcefield(source_path("data/forcefields/matsui1994.yaml"));
  try {
    ff.species_for("Fe", "crystal hematite.cif");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "species.Fe");
    const std::string w = e.what();
    EXPECT_NE(w.find("Matsui1994"), std::string::npos) << w;
    EXPECT_NE(w.find("matsui1994.yaml"), std::string::npos) << w;
    EXPECT_NE(w.find("Fe"), std::string::npos) << w;
  }
}

TEST(PairForms, UnknownFormAndBadPairsNameTheKey) {
  auto expect_key = [&](const std::string& body, const std::string& key, const std::string& needle) {
    const std::string p = write_ff(body);
    try {
      read_forcefield(p);
      FAIL() << body;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string sp = "species: {O: {charge: -1}, Al: {charge: 1.5}}\n";
  expect_key(sp + "pairs: {Al-O: {form: tersoff, A: 1, source: s}}\n", "pairs.Al-O.form", "tersoff");
  expect_key(sp + "pairs: {Al-O: {form: buckingham, A: 1, rho: 0, C: 1, source: s}}\n", "pairs.Al-O.rho", "");
  expect_key(sp + "pairs: {Al-Cr: {form: lj, epsilon: 1, sigma: 2, source: s}}\n", "pairs.Al-Cr", "Cr");
  expect_key(sp + "pairs: {Al-O: {form: lj, epsilon: 1, sigma: 2}}\n", "pairs.Al-O.source", "");
  expect_key(sp + "pairs: {Al-O: {form: lj, epsilon: 1, sigma: 2, source: s}, O-Al: {form: lj, epsilon: 1, sigma: 2, source: s}}\n",
             "pairs.O-Al", "second entry");
  expect_key(sp, "pairs", "no short-range");
}

// --- each form against the direct sum --------------------------------------------------

TEST(PairForms, ExplicitPairLjEqualsClayffMixingExactly) {
  // CLAYFF's mixed values written out per pair must give the version-1 energy.
  ForceField v1 = read_forcefield(source_path("data/forcefields/clayff.yaml"));
  std::string body = "species: {O: {charge: -1.05}, Al: {charge: 1.575}}\npairs:\n";
  for (auto [a, b] : {std::pair<const char*, const char*>{"Al", "Al"}, {"Al", "O"}, {"O", "O"}}) {
    const Species &A = v1.species_for(a, "t"), &B = v1.species_for(b, "t");
    body += strprintf("  %s-%s: {form: lj, epsilon: %.17g, sigma: %.17g, source: mixed CLAYFF}\n", a, b,
                      v1.epsilon_ij(A, B), v1.sigma_ij(A, B));
  }
  Slabs s = setup(write_ff(body));
  Slabs ref = setup(source_path("data/forcefields/clayff.yaml"));
  const Interaction in = s.ff.interaction;
  LammpsEnergy a(s.slabs, s.ff, in, engine_options());
  LammpsEnergy b(ref.slabs, ref.ff, in, engine_options());
  const Eigen::Vector3d d(0.1, 0.05, 0.3);
  const double ea = a.energy_at(d), eb = b.energy_at(d);
  EXPECT_NEAR(ea, eb, 1e-9 * std::abs(eb));
  expect_matches_direct_sum(s, in, 1e-8);
}

TEST(PairForms, BuckinghamMatchesDirectSumForEveryCoulombMethod) {
  // Plain Buckingham (sigma = 0) for Al-O, Born-Mayer-Huggins (sigma != 0) for O-O.
  Slabs s = setup(write_ff(
      "species: {O: {charge: -1.2}, Al: {charge: 1.8}}\npairs:\n"
      "  Al-O: {form: buckingham, A: 1460.3, rho: 0.29912, C: 0.0, source: test}\n"
      "  O-O: {form: buckingham, A: 0.05, rho: 0.3, sigma: 3.0, C: 27.88, source: test}\n"));
  expect_matches_direct_sum(s, s.ff.interaction, 1e-8);
  expect_matches_direct_sum(s, with_coulomb(s.ff.interaction, CoulombMethod::dsf), 1e-5);
}

TEST(PairForms, MorseR12MatchesDirectSumForEveryCoulombMethod) {
  Slabs s = setup(source_path("data/forcefields/pedone2006.yaml"));
  Interaction cut = s.ff.interaction;
  cut.lj_cutoff_A = 8.0;
  cut.coulomb_cutoff_A = 8.0;
  expect_matches_direct_sum(s, with_coulomb(cut, CoulombMethod::cut), 1e-8);
  expect_matches_direct_sum(s, with_coulomb(cut, CoulombMethod::dsf), 1e-5);
}

TEST(PairForms, MorseR12TaperOfTheR12TermIsLammpsLennardMdf) {
  // A pure r^-12 term with a large C: the last 1 A before the cut-off is tapered in both.
  Slabs s = setup(write_ff(
      "species: {O: {charge: -1.2}, Al: {charge: 1.8}}\npairs:\n"
      "  O-O: {form: morse_r12, D: 0, alpha: 1, r0: 3, C12: 3.0e6, source: test}\n"));
  Interaction in = s.ff.interaction;
  in.lj_cutoff_A = 4.5;  // taper over 3.5-4.5 A, where O-O pairs are
  expect_matches_direct_sum(s, in, 1e-8);
}

// PPPM through hybrid/overlay against Ewald: test_references.cpp.

// --- Buckingham collapse -----------------------------------------------------------------

TEST(PairForms, BuckinghamBarrierIsWhereTheDerivativeVanishes) {
  ForceField ff = read_forcefield(source_path("data/forcefields/matsui1994.yaml"));
  auto c = ff.collapses(units::coulomb_eV_A);
  ASSERT_EQ(c.size(), 3u);  // Al-Al, Al-O, O-O
  for (const auto& b : c) {
    const PairTerm& t = *ff.terms(b.a, b.b)[0];
    const double qq = units::coulomb_eV_A * ff.species_for(b.a, "t").charge_e * ff.species_for(b.b, "t").charge_e;
    auto V = [&](double r) { return t.energy(r) + qq / r; };
    const double h = 1e-4;
    EXPECT_GT(V(b.r_barrier_A), V(b.r_barrier_A - h)) << b.a << "-" << b.b;
    EXPECT_GT(V(b.r_barrier_A), V(b.r_barrier_A + h)) << b.a << "-" << b.b;
    EXPECT_LT(V(0.5 * b.r_barrier_A), V(b.r_barrier_A));  // falls inside: the collapse
    EXPECT_GT(b.r_barrier_A, 0.1);
    EXPECT_LT(b.r_barrier_A, 1.5);
  }
}

TEST(PairForms, BuckinghamCollapseIsReportedNotFittedAsAMinimum) {
  // A Buckingham O-O with a large C (barrier near 2.6 A) and a repulsive Al-O: at small
  // gaps facing O atoms are inside their barrier, the O-O r^-6 attraction pulls the slabs
  // together and the Al-O repulsion stops them, so the raw energy curve has a minimum
  // there. That minimum is not physical: the probe must refuse it, naming the collapse.
  auto dir = oxfric::test::fresh_dir("collapse");
  auto ff_text = [](double C) {
    return strprintf(
        "species: {O: {charge: -1.2}, Al: {charge: 1.8}}\npairs:\n"
        "  Al-O: {form: buckingham, A: 1460.3, rho: 0.29912, C: 0.0, source: test}\n"
        "  O-O: {form: buckingham, A: 22764.0, rho: 0.149, C: %g, source: test}\n", C);
  };
  const std::string ff = write_ff(ff_text(400.0));
  Slabs s = setup(ff);
  auto col = s.ff.collapses(units::coulomb_eV_A);
  ASSERT_EQ(col.size(), 1u);
  const double rb = col[0].r_barrier_A;
  // The raw curve, evaluated directly: it has a first local minimum, and there some
  // upper-lower O-O pair is inside the barrier.
  const double start = 0.02, step = 0.01;
  SlabOptions o;
  o.reference_gap = start;
  o.max_gap = 3.0;
  SlabSystem slabs = build_slabs(s.crystal, s.ff, s.scene, o);
  LammpsEnergy lmp(slabs, s.ff, s.ff.interaction, engine_options());
  std::vector<double> e;
  for (int i = 0; i < 80; ++i) e.push_back(lmp.energy_at(Eigen::Vector3d(0, 0, i * step)));
  const int raw = first_local_minimum(e);
  ASSERT_GT(raw, 0) << "the raw curve must have a (spurious) minimum for this test to bite";
  double closest_oo = 1e9;
  for (long i = 0; i < slabs.size(); ++i)
    for (long j = 0; j < slabs.size(); ++j)
      if (slabs.body[i] == upper && slabs.body[j] == lower && slabs.species[slabs.type[i] - 1] == "O" &&
          slabs.species[slabs.type[j] - 1] == "O") {
        Eigen::Vector3d d = slabs.position[i] + Eigen::Vector3d(0, 0, raw * step) - slabs.position[j];
        d.x() -= slabs.box_x * std::round(d.x() / slabs.box_x);
        d.y() -= slabs.box_y * std::round(d.y() / slabs.box_y);
        closest_oo = std::min(closest_oo, d.norm());
      }
  ASSERT_LT(closest_oo, rb) << "the raw minimum must lie inside the collapse region";

  auto scene_path = dir / "scene.yaml";
  oxfric::test::write_text(scene_path, oxfric::test::tiny_scene(source_path("data/crystals/corundum.cif"), ff,
                                                                "{start: 0.02, stop: 3.0, step: 0.01}"));
  ProbeScene scene = read_probe_scene(scene_path.string());
  try {
    run_probe(scene, ff, (dir / "lammps.log").string());
    FAIL() << "a minimum inside the Buckingham collapse region was reported";
  } catch (const InputError& err) {
    EXPECT_EQ(err.key(), "z_scan");
    EXPECT_NE(std::string(err.what()).find("collapse"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("O-O"), std::string::npos) << err.what();
  }

  // With a smaller C the physical minimum lies beyond the collapse region: it is found,
  // and the excluded prefix is reported.
  const std::string ff2 = write_ff(ff_text(300.0));
  oxfric::test::write_text(scene_path, oxfric::test::tiny_scene(source_path("data/crystals/corundum.cif"), ff2,
                                                                "{start: 0.02, stop: 3.0, step: 0.01}"));
  ProbeResult r = run_probe(read_probe_scene(scene_path.string()), ff2, (dir / "lammps2.log").string());
  EXPECT_GT(r.collapse.z_points_collapsed, 0);
  EXPECT_GT(r.z_min, r.collapse.z_collapse_below_gap + 5 * 0.01);
  EXPECT_FALSE(r.collapse.raw_minimum_in_collapse);
  EXPECT_GT(r.collapse.worst_distance_A, r.collapse.worst_barrier_A);
}

// --- the 2-D scan ---------------------------------------------------------------------------

TEST(Scan2D, SceneKeysAreChecked) {
  auto dir = oxfric::test::fresh_dir("s2d");
  auto expect_key = [&](const std::string& extra, const std::string& key) {
    auto p = dir / "s.yaml";
    oxfric::test::write_text(p, oxfric::test::tiny_scene("a.cif", "f.yaml", "{start: 0.5, stop: 3.0, step: 0.02}", extra));
    try {
      read_probe_scene(p.string());
      FAIL() << extra;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  expect_key("scan_2d: {half_range: 0.2, step: 0.15}\n", "scan_2d.step");
  expect_key("scan_2d: {half_range: 0.2, step: 0.05, fit_radius: 0.3}\n", "scan_2d.fit_radius");
  expect_key("scan_2d: {half_range: 0.2, step: 0.05, radius: 0.1}\n", "scan_2d.radius");
}

TEST(Scan2D, CurvatureTensorIsIsotropicAtTheThreeFoldBulkRegistry) {
  // Rigid corundum slabs in bulk registry: the energy as a function of the lateral offset
  // has the three-fold symmetry of the c axis, so its curvature tensor at the registry must
  // be isotropic (H_xx = H_yy, H_xy = 0) whatever the force field.
  auto dir = oxfric::test::fresh_dir("s2d");
  for (const char* ff : {"data/forcefields/clayff.yaml", "data/forcefields/pedone2006.yaml"}) {
    auto scene_path = dir / "scene.yaml";
    oxfric::test::write_text(scene_path, oxfric::test::tiny_scene(source_path("data/crystals/corundum.cif"),
                                                                  source_path(ff), "{start: 0.3, stop: 2.5, step: 0.01}",
                                                                  "scan_2d: {half_range: 0.12, step: 0.02}\n"));
    ProbeResult r = run_probe(read_probe_scene(scene_path.string()), source_path(ff), (dir / "l.log").string());
    ASSERT_TRUE(r.scan_2d.done);
    const auto& f = r.scan_2d.fit;
    EXPECT_EQ(r.scan_2d.energy.size(), 13u * 13u);
    const double k = 0.5 * (f.hxx() + f.hyy());
    ASSERT_GT(k, 0) << ff;
    // Equal to 0.5 % (higher-order terms of the grid, not symmetry, limit this)...
    EXPECT_LT(std::abs(f.hxx() - f.hyy()), 5e-3 * k) << ff;
    EXPECT_LT(std::abs(f.hxy()), 5e-3 * k) << ff;
    EXPECT_LT(r.scan_2d.principal.anisotropy, 5e-3) << ff;
    // ...and H_xx is the curvature the 1-D x scan sees in its narrowest window.
    EXPECT_NEAR(f.hxx(), r.x.windows.front().fit.k(), 0.02 * k) << ff;
  }
}
