// The probe's answers against references computed here, independently of the probe's scan,
// its z refinement and its fits:
//  - z_min against the first minimum of the direct pair sum (pair_energy.cpp, no LAMMPS),
//    located by golden section;
//  - the PPPM path (LammpsEnergy with PPPM, compute group/group with its k-space part) and
//    DSF against LAMMPS's Ewald sum, set up here from the same slabs with its own commands
//    (kspace_style ewald at 1e-8, not through LammpsEnergy), k fitted here by least squares;
//  - the PPPM path through the oxfric binary against the same reference.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <sys/wait.h>

#include <mpi.h>
#include <lammps/library.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "oxfric/common/format.hpp"
#include "oxfric/common/log.hpp"
#include "oxfric/probe/crystal.hpp"
#include "oxfric/probe/forcefield.hpp"
#include "oxfric/probe/lammps_engine.hpp"
#include "oxfric/probe/pair_energy.hpp"
#include "oxfric/probe/probe.hpp"
#include "oxfric/probe/scene.hpp"
#include "oxfric/probe/slabs.hpp"
#include "probe_test_util.hpp"
#include "reference_minimum.hpp"

using namespace oxfric;
using namespace oxfric::probe;
using oxfric::test::first_minimum;
using oxfric::test::source_path;

namespace {

const bool kQuiet = (oxfric::set_log_level(oxfric::LogLevel::quiet), true);

ProbeScene scene_with(const std::string& z, const std::string& interaction) {
  auto dir = oxfric::test::fresh_dir("ref");
  std::string text = oxfric::test::tiny_scene(source_path("data/crystals/corundum.cif"),
                                              source_path("data/forcefields/clayff.yaml"), z);
  const auto pos = text.find("interaction:");
  text = text.substr(0, pos) + "interaction: " + interaction + "\n";
  oxfric::test::write_text(dir / "scene.yaml", text);
  return read_probe_scene((dir / "scene.yaml").string());
}

std::string log_path() { return (oxfric::test::fresh_dir("reflog") / "lammps.log").string(); }

// k = 2 c2 of E = c0 + c1 s + c2 s^2, least squares by the normal equations (written here).
double fitted_k(const std::vector<double>& s, const std::vector<double>& e) {
  double S[5] = {0}, T[3] = {0};
  for (std::size_t i = 0; i < s.size(); ++i) {
    double p = 1;
    for (int k = 0; k < 5; ++k) {
      S[k] += p;
      if (k < 3) T[k] += p * e[i];
      p *= s[i];
    }
  }
  Eigen::Matrix3d A;
  A << S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4];
  const Eigen::Vector3d c = A.ldlt().solve(Eigen::Vector3d(T[0], T[1], T[2]));
  return 2 * c(2);
}

// LAMMPS's Ewald sum on the slabs, set up here (not by LammpsEnergy): a version-1 field's LJ
// mixed by LAMMPS with lj/cut/coul/long (a version-2 field's sub-styles with coul/long), kspace_style ewald with the slab correction, and the slab-slab
// energy from compute group/group with its k-space part. Each point is a fresh 'run 0'
// after displace_atoms from the stored positions.
class EwaldReference {
 public:
  EwaldReference(const SlabSystem& s, const ForceField& ff, double cutoff, double accuracy,
                 double slab_factor) {
    ensure_mpi();
    const char* args[] = {"ref", "-screen", "none", "-log", "none", "-nocite"};
    lmp_ = lammps_open(6, const_cast<char**>(args), MPI_COMM_WORLD, nullptr);
    auto cmd = [&](const std::string& c) { lammps_command(lmp_, c.c_str()); };
    cmd("units metal");
    cmd("atom_style charge");
    cmd("atom_modify map array");
    cmd("boundary p p f");
    cmd("region box block 0 " + format_number(s.box_x, 17) + " 0 " + format_number(s.box_y, 17) +
        " " + format_number(s.box_zlo, 17) + " " + format_number(s.box_zhi, 17));
    cmd("create_box " + std::to_string(s.species.size()) + " box");
    for (std::size_t t = 0; t < s.species.size(); ++t)
      cmd("mass " + std::to_string(t + 1) + " " + format_number(s.type_mass_amu[t], 17));
    for (long i = 0; i < s.size(); ++i)
      cmd("create_atoms " + std::to_string(s.type[i]) + " single " +
          format_number(s.position[i].x(), 17) + " " + format_number(s.position[i].y(), 17) + " " +
          format_number(s.position[i].z(), 17) + " units box");
    cmd("group lower id 1:" + std::to_string(s.lower_atoms));
    cmd("group upper id " + std::to_string(s.lower_atoms + 1) + ":" + std::to_string(s.size()));
    for (long i = 0; i < s.size(); ++i)
      cmd("set atom " + std::to_string(i + 1) + " charge " + format_number(s.charge[i], 17));
    if (ff.mixed_lj()) {
      cmd("pair_style lj/cut/coul/long " + format_number(cutoff, 17));
      for (std::size_t t = 0; t < s.species.size(); ++t) {
        const Species& sp = ff.species_for(s.species[t], "reference");
        cmd("pair_coeff " + std::to_string(t + 1) + " " + std::to_string(t + 1) + " " +
            format_number(sp.epsilon_eV, 17) + " " + format_number(sp.sigma_A, 17));
      }
      cmd("pair_modify mix " + ff.mixing);
    } else {
      // version 2: the short-range sub-styles as the probe writes them (checked against the
      // direct sum in test_pair_forms.cpp), overlaid with coul/long
      Interaction in = ff.interaction;
      in.coulomb = CoulombMethod::pppm;
      in.lj_cutoff_A = in.coulomb_cutoff_A = cutoff;
      for (const std::string& c : pair_setup_commands(s, ff, in)) cmd(c);
    }
    cmd("kspace_style ewald " + format_number(accuracy, 17));
    cmd("kspace_modify slab " + format_number(slab_factor, 17));
    cmd("compute inter lower group/group upper pair yes kspace yes");
    cmd("thermo_style custom step pe c_inter");
    cmd("run 0 post no");
  }
  ~EwaldReference() { lammps_close(lmp_); }
  double energy_at(const Eigen::Vector3d& d) {
    const Eigen::Vector3d delta = d - at_;
    lammps_command(lmp_, ("displace_atoms upper move " + format_number(delta.x(), 17) + " " +
                          format_number(delta.y(), 17) + " " + format_number(delta.z(), 17) +
                          " units box").c_str());
    at_ = d;
    lammps_command(lmp_, "run 0 post no");
    return *static_cast<double*>(lammps_extract_compute(lmp_, "inter", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR));
  }

 private:
  void* lmp_ = nullptr;
  Eigen::Vector3d at_ = Eigen::Vector3d::Zero();
};

SlabSystem untrimmed_slabs(const ProbeScene& sc, const Crystal& c, const ForceField& ff) {
  SlabOptions o;
  o.reference_gap = sc.z_scan.start;
  o.max_gap = sc.z_scan.stop;
  o.lateral_reach = sc.lateral_half_range;
  return build_slabs(c, ff, sc, o);
}

}  // namespace

// The grid is placed so that the true minimum lies 0.4 step above a grid point: reporting the
// grid point unrefined is 0.004 A off, a refinement of the wrong sign 0.008 A; measured
// |z_min - reference| = 4e-5 A.
TEST(ProbeReference, ZMinIsTheFirstMinimumOfTheDirectPairSum) {
  const std::string dsf = "{lj_cutoff: 8.0, coulomb: {method: dsf, cutoff: 8.0, alpha: 0.2}}";
  const ForceField ff = read_forcefield(source_path("data/forcefields/clayff.yaml"));
  const Crystal crystal = read_crystal(source_path("data/crystals/corundum.cif"));
  const ProbeScene wide = scene_with("{start: 0.3, stop: 1.2, step: 0.01}", dsf);
  const Interaction in = read_interaction(*wide.interaction_override, &ff.interaction);
  const SlabSystem s = untrimmed_slabs(wide, crystal, ff);
  const double C = 14.399645;  // LAMMPS metal units' qqr2e, eV A / e^2
  auto E = [&](double g) {
    return direct_interaction_energy(s, ff, in, C, Eigen::Vector3d(0, 0, g - s.reference_gap)).total();
  };
  const double z_ref = first_minimum(E, 0.3, 1.2, 0.05);

  const double h = 0.01;
  const double start = z_ref - 0.4 * h - 20 * h;  // a grid point 0.4 step below the minimum
  const ProbeScene sc = scene_with("{start: " + format_number(start, 17) + ", stop: " +
                                       format_number(start + 0.6, 17) +
                                       ", step: 0.01, stop_after_minimum: 6}",
                                   dsf);
  const ProbeResult r = run_probe(sc, sc.forcefield_path, log_path());
  const double grid = r.z_curve.displacement[r.z_grid_min_index];
  std::printf("direct pair sum: first minimum at gap %.6f A; probe: z_min %.6f +- %.6f A (grid "
              "point %.6f, the minimum %.3f steps above it)\n",
              z_ref, r.z_min, r.z_min_error, grid, (z_ref - grid) / h);
  ASSERT_NEAR((z_ref - grid) / h, 0.4, 0.01) << "the grid is not where the test put it";
  EXPECT_NEAR(r.z_min, z_ref, 5e-4);
  // E_min is the energy at the grid minimum (DSF self energy subtracted): the direct sum's
  EXPECT_NEAR(r.E_min, E(grid), 1e-5 * std::abs(r.E_min));
}

namespace {

// CLAYFF on the tiny slabs, LJ and Coulomb real-space cut-off 10 A; z scanned around the
// first minimum; x and y over +-0.2 A in 0.02 A steps, fitted over the whole range.
const std::string kZ = "{start: 0.45, stop: 0.75, step: 0.01, stop_after_minimum: 6}";
const std::string kPppm = "{lj_cutoff: 10.0, coulomb: {method: pppm, cutoff: 10.0, accuracy: 1.0e-5}}";
constexpr double kEwaldAccuracy = 1e-8;  // k changes by 4e-6 relative from 1e-8 to 1e-10
constexpr double kSlabFactor = 3.0;      // k and E unchanged to 1e-9 at 6.0

struct Reference {
  ProbeResult pppm;            // the probe's own run with PPPM 1e-5
  double pppm_kx_ewald = 0;    // Ewald k_x on the PPPM run's displacements and height
  std::vector<double> pppm_z_ewald;  // Ewald energies at the PPPM run's z points
  double z_min = 0, k_x = 0, E_min = 0;  // Ewald's own: first minimum, k_x there, E there
};

const Reference& reference() {
  static const Reference ref = [] {
    Reference R;
    const ForceField ff = read_forcefield(source_path("data/forcefields/clayff.yaml"));
    const Crystal crystal = read_crystal(source_path("data/crystals/corundum.cif"));
    const ProbeScene sc = scene_with(kZ, kPppm);
    R.pppm = run_probe(sc, sc.forcefield_path, log_path());
    const SlabSystem s = untrimmed_slabs(sc, crystal, ff);
    EwaldReference ew(s, ff, 10.0, kEwaldAccuracy, kSlabFactor);
    const double g0 = s.reference_gap;
    std::vector<double> offsets;  // the scene's lateral points, +-0.2 A in 0.02 A steps
    for (int i = -10; i <= 10; ++i) offsets.push_back(0.02 * i);
    auto lateral_k = [&](double z) {
      std::vector<double> e;
      for (double t : offsets) e.push_back(ew.energy_at(Eigen::Vector3d(t, 0, z - g0)));
      return fitted_k(offsets, e);
    };
    R.pppm_kx_ewald = lateral_k(R.pppm.z_min);
    for (double g : R.pppm.z_curve.displacement) R.pppm_z_ewald.push_back(ew.energy_at(Eigen::Vector3d(0, 0, g - g0)));
    auto E = [&](double g) { return ew.energy_at(Eigen::Vector3d(0, 0, g - g0)); };
    R.z_min = first_minimum(E, 0.45, 0.75, 0.03, 2e-5);
    R.E_min = E(R.z_min);
    R.k_x = lateral_k(R.z_min);
    std::printf("Ewald (%g, slab %g): z_min %.5f A, k_x %.5f eV/A^2, E_min %.6f eV; PPPM 1e-5 probe: "
                "z_min %.5f, k_x %.5f, E_min %.6f; Ewald k_x at the PPPM run's height %.5f\n",
                kEwaldAccuracy, kSlabFactor, R.z_min, R.k_x, R.E_min, R.pppm.z_min, R.pppm.x.fit.k(),
                R.pppm.E_min, R.pppm_kx_ewald);
    return R;
  }();
  return ref;
}

}  // namespace

// The probe's PPPM path (no intra-slab exclusions, compute group/group with kspace yes, slab
// correction) against Ewald on the same points. Measured: k_x 0.19 % low, energies 1.6e-4
// below Ewald's (nearly constant along z), z_min 1.3e-4 A high.
TEST(ProbeReference, PppmPathMatchesEwald) {
  const Reference& R = reference();
  const ProbeResult& p = R.pppm;
  EXPECT_NEAR(p.x.fit.k() / R.pppm_kx_ewald, 1.0, 3e-3);
  EXPECT_NEAR(p.x.fit.k() / R.k_x, 1.0, 3e-3);
  EXPECT_NEAR(p.z_min, R.z_min, 5e-4);
  ASSERT_EQ(p.z_curve.energy.size(), R.pppm_z_ewald.size());
  for (std::size_t i = 0; i < R.pppm_z_ewald.size(); ++i)
    EXPECT_NEAR(p.z_curve.energy[i], R.pppm_z_ewald[i], 4e-4 * std::abs(R.pppm_z_ewald[i]))
        << "gap " << p.z_curve.displacement[i];
}

// docs/probe.md "Error against run time": DSF 12 A (the default) about 0.5 % low in k, DSF
// 24 A about 0.3 % high, DSF 8 A several % low. Measured here against Ewald: k_x -5.7 %,
// -0.59 %, +0.26 %; E_min -6.7 %, -4.7 %, -1.5 % (the absolute energy converges more slowly
// than its curvature).
TEST(ProbeReference, DsfApproachesEwaldWithinTheDocumentedGaps) {
  const Reference& R = reference();
  struct Row {
    const char* yaml;
    double k_gap, e_gap;  // largest |relative error| allowed
  };
  double last = 1;
  for (const Row& row : {Row{"{lj_cutoff: 10.0, coulomb: {method: dsf, cutoff: 8.0, alpha: 0.2}}", 0.08, 0.09},
                         Row{"{lj_cutoff: 10.0, coulomb: {method: dsf, cutoff: 12.0, alpha: 0.2}}", 0.008, 0.06},
                         Row{"{lj_cutoff: 10.0, coulomb: {method: dsf, cutoff: 24.0, alpha: 0.1}}", 0.004, 0.02}}) {
    const ProbeScene sc = scene_with(kZ, row.yaml);
    const ProbeResult r = run_probe(sc, sc.forcefield_path, log_path());
    const double dk = r.x.fit.k() / R.k_x - 1, de = r.E_min / R.E_min - 1;
    std::printf("%s: k_x %+.3f %%, E_min %+.3f %%, z_min %+.5f A against Ewald\n", row.yaml, 100 * dk,
                100 * de, r.z_min - R.z_min);
    EXPECT_LT(std::abs(dk), row.k_gap) << row.yaml;
    EXPECT_LT(std::abs(de), row.e_gap) << row.yaml;
    EXPECT_LT(std::abs(dk), last) << "k does not approach Ewald as the cut-off grows: " << row.yaml;
    last = std::abs(dk);
  }
}

// A version-2 field (Pedone's Morse + C/r^12, hybrid/overlay with coul/long) through the PPPM
// path at three displacements against Ewald. Measured at PPPM accuracy 1e-6: within 1.2e-5
// relative (at 1e-5: 2-4e-4, a few meV).
TEST(ProbeReference, PppmThroughHybridOverlayMatchesEwald) {
  auto dir = oxfric::test::fresh_dir("refpf");
  const std::string ffp = source_path("data/forcefields/pedone2006.yaml");
  oxfric::test::write_text(dir / "scene.yaml", oxfric::test::tiny_scene(source_path("data/crystals/corundum.cif"), ffp));
  const ProbeScene sc = read_probe_scene((dir / "scene.yaml").string());
  const ForceField ff = read_forcefield(ffp);
  SlabOptions o;
  o.reference_gap = 1.0;
  o.max_gap = 3.0;
  o.lateral_reach = 0.5;
  const SlabSystem s = build_slabs(read_crystal(source_path("data/crystals/corundum.cif")), ff, sc, o);
  Interaction p = ff.interaction;
  p.coulomb = CoulombMethod::pppm;
  p.lj_cutoff_A = p.coulomb_cutoff_A = 10.0;
  p.pppm_accuracy = 1e-6;
  EngineOptions e;
  e.log_path = log_path();
  e.exclude_intra = false;
  LammpsEnergy pppm(s, ff, p, e);
  EwaldReference ew(s, ff, 10.0, kEwaldAccuracy, kSlabFactor);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0, 0, -0.5), Eigen::Vector3d(0.13, -0.07, -0.4),
                                   Eigen::Vector3d(0, 0, 0.5)}) {
    const double a = pppm.energy_at(d), b = ew.energy_at(d);
    std::printf("Pedone, gap %.2f A, offset (%.2f, %.2f): PPPM %.6f eV, Ewald %.6f eV (%+.1e)\n",
                s.reference_gap + d.z(), d.x(), d.y(), a, b, a / b - 1);
    EXPECT_NEAR(a, b, 5e-5 * std::abs(b)) << d.transpose();
  }
}

// The PPPM path through the oxfric binary (docs/probe.md): the same scene as above, exit 0,
// probe.yaml states PPPM, and its z_min and k_x are Ewald's within the PPPM gaps above.
TEST(ProbeReference, PppmSceneThroughTheBinaryMatchesEwald) {
  const Reference& R = reference();
  auto dir = oxfric::test::fresh_dir("refbin");
  std::string text = oxfric::test::tiny_scene(source_path("data/crystals/corundum.cif"),
                                              source_path("data/forcefields/clayff.yaml"), kZ);
  text = text.substr(0, text.find("interaction:")) + "interaction: " + kPppm + "\n";
  oxfric::test::write_text(dir / "scene.yaml", text);
  const std::string cmd = std::string(OXFRIC_BINARY_DIR) + "/bin/oxfric -q probe --scene " +
                          (dir / "scene.yaml").string() + " --out " + (dir / "out").string() + " 2>" +
                          (dir / "log").string();
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << cmd;
  const YAML::Node p = YAML::LoadFile((dir / "out" / "probe.yaml").string());
  EXPECT_EQ(p["forcefield"]["coulomb"]["method"].as<std::string>(), "pppm");
  EXPECT_DOUBLE_EQ(p["forcefield"]["coulomb"]["accuracy"].as<double>(), 1e-5);
  EXPECT_NEAR(p["k_x"]["value"].as<double>() / R.k_x, 1.0, 3e-3);
  EXPECT_NEAR(p["z_min"]["value"].as<double>(), R.z_min, 5e-4);
  EXPECT_NEAR(p["E_min"]["value"].as<double>() / R.E_min, 1.0, 4e-4);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "lammps.log"));
}
