#include "oxfric/probe/lammps_engine.hpp"

#include <mpi.h>
#include <lammps/library.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "oxfric/common/errors.hpp"
#include "oxfric/common/format.hpp"
#include "oxfric/common/log.hpp"

namespace oxfric::probe {

int ensure_mpi() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    MPI_Init(nullptr, nullptr);
    std::atexit([] {
      int fin = 0;
      MPI_Finalized(&fin);
      if (!fin) MPI_Finalize();
    });
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int mpi_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

namespace {
std::string num(double v) { return format_number(v, 15); }
}  // namespace

void LammpsEnergy::command(const std::string& c) {
  log_debug("lammps> " + c);
  lammps_command(lmp_, c.c_str());
}

LammpsEnergy::LammpsEnergy(const SlabSystem& s, const ForceField& ff, const Interaction& in,
                           const EngineOptions& opt)
    : in_(in) {
  if (!in.is_cutoff() && opt.exclude_intra)
    throw RunError("excluding intra-slab pairs gives wrong energies with PPPM; "
                   "use a cut-off Coulomb method or exclude_intra = false");
  ensure_mpi();
  std::vector<std::string> args = {"oxfric", "-screen", "none", "-log", opt.log_path, "-nocite"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  lmp_ = lammps_open(static_cast<int>(argv.size()), argv.data(), MPI_COMM_WORLD, nullptr);
  if (!lmp_) throw RunError("could not create a LAMMPS instance");

  const int ntypes = static_cast<int>(s.species.size());
  command("units metal");
  command("atom_style charge");
  command("atom_modify map array");
  command("boundary p p f");
  // Split only in x and y: a split along z unbalances the load ~8x (all work is at the interface).
  command("processors * * 1");
  command("region box block 0 " + num(s.box_x) + " 0 " + num(s.box_y) + " " + num(s.box_zlo) +
          " " + num(s.box_zhi));
  command("create_box " + std::to_string(ntypes) + " box");
  for (int t = 0; t < ntypes; ++t)
    command("mass " + std::to_string(t + 1) + " " + num(s.type_mass_amu[t]));

  const int n = static_cast<int>(s.size());
  std::vector<int> id(n), type(n);
  std::vector<double> x(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    id[i] = i + 1;
    type[i] = s.type[i];
    for (int k = 0; k < 3; ++k) x[3 * i + k] = s.position[i][k];
  }
  // Every rank passes all atoms; LAMMPS keeps those in its sub-domain.
  const int created = lammps_create_atoms(lmp_, n, id.data(), type.data(), x.data(), nullptr,
                                          nullptr, 0);
  (void)created;
  const double natoms = lammps_get_natoms(lmp_);
  if (static_cast<long>(natoms) != s.size())
    throw RunError("LAMMPS holds " + num(natoms) + " atoms, expected " + std::to_string(s.size()) +
                   " (atoms outside the box?)");
  command("group lower id 1:" + std::to_string(s.lower_atoms));
  command("group upper id " + std::to_string(s.lower_atoms + 1) + ":" + std::to_string(n));
  for (int t = 0; t < ntypes; ++t) {
    const Species& sp = ff.species_for(s.species[t], "LAMMPS setup");
    command("set type " + std::to_string(t + 1) + " charge " + num(sp.charge_e));
  }
  if (std::abs(ff.dielectric - 1.0) > 0) command("dielectric " + num(ff.dielectric));

  switch (in.coulomb) {
    case CoulombMethod::cut:
      command("pair_style lj/cut/coul/cut " + num(in.lj_cutoff_A) + " " + num(in.coulomb_cutoff_A));
      break;
    case CoulombMethod::dsf:
      command("pair_style lj/cut/coul/dsf " + num(in.dsf_alpha_per_A) + " " + num(in.lj_cutoff_A) +
              " " + num(in.coulomb_cutoff_A));
      break;
    case CoulombMethod::pppm:
      command("pair_style lj/cut/coul/long " + num(in.lj_cutoff_A) + " " + num(in.coulomb_cutoff_A));
      break;
  }
  for (int t = 0; t < ntypes; ++t) {
    const Species& sp = ff.species_for(s.species[t], "LAMMPS setup");
    command("pair_coeff " + std::to_string(t + 1) + " " + std::to_string(t + 1) + " " +
            num(sp.epsilon_eV) + " " + num(sp.sigma_A));
  }
  // LAMMPS mixes geometrically unless told otherwise.
  command(std::string("pair_modify mix ") + ff.mixing);
  if (in.coulomb == CoulombMethod::pppm) {
    command("kspace_style pppm " + num(in.pppm_accuracy));
    command("kspace_modify slab " + num(in.slab_factor));
  }
  command("neighbor " + num(opt.neighbor_skin) + " bin");
  command("neigh_modify every 1 delay 0 check yes");
  if (opt.exclude_intra) {
    command("neigh_modify exclude group lower lower");
    command("neigh_modify exclude group upper upper");
  }
  use_pe_ = opt.exclude_intra;
  // lj/cut/coul/dsf has no single() in this LAMMPS, so compute group/group cannot use it.
  has_group_group_ = in.coulomb != CoulombMethod::dsf;
  if (has_group_group_)
    command(std::string("compute inter lower group/group upper pair yes kspace ") +
            (in.coulomb == CoulombMethod::pppm ? "yes" : "no"));
  command("thermo_style custom step pe");
  command("thermo 100000000");
  command("timestep 1.0");
  command("run 0 post no");
  if (in.coulomb == CoulombMethod::dsf) {
    // With intra-slab pairs excluded, pe = slab-slab energy + the DSF self energy
    // -(e_shift/2 + alpha/sqrt(pi)) C q_i^2 per atom (LAMMPS pair_lj_cut_coul_dsf.cpp),
    // a constant that is subtracted here.
    const double a = in.dsf_alpha_per_A, rc = in.coulomb_cutoff_A;
    const double f_shift = -(std::erfc(a * rc) / (rc * rc) +
                             2.0 / std::sqrt(M_PI) * a * std::exp(-a * a * rc * rc) / rc);
    const double e_shift = std::erfc(a * rc) / rc - f_shift * rc;
    double q2 = 0;
    for (double q : s.charge) q2 += q * q;
    pe_offset_ = -(e_shift / 2 + a / std::sqrt(M_PI)) * q2 * coulomb_constant() / ff.dielectric;
  }
}

LammpsEnergy::~LammpsEnergy() {
  if (lmp_) lammps_close(lmp_);
}

int LammpsEnergy::version() const { return lammps_version(lmp_); }

double LammpsEnergy::coulomb_constant() const {
  void* p = lammps_extract_global(lmp_, "qqr2e");
  return p ? *static_cast<double*>(p) : 14.399645;
}

double LammpsEnergy::group_group_energy() {
  if (!has_group_group_) throw RunError("compute group/group is not available with coul/dsf");
  void* p = lammps_extract_compute(lmp_, "inter", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
  if (!p) throw RunError("LAMMPS compute group/group returned nothing");
  return *static_cast<double*>(p);
}

void LammpsEnergy::move_by(const Eigen::Vector3d& delta) {
  // fix move displaces the upper atoms by v*dt per step (dt = 1 ps, v in Å/ps).
  // The same fix is reused while the step repeats (a scan); a new one costs a setup.
  const bool same = (delta - fix_step_).norm() < 1e-12;
  if (!same) {
    if (fix_count_ > 0) command("unfix move_upper");
    command("fix move_upper upper move linear " + num(delta.x()) + " " + num(delta.y()) + " " +
            num(delta.z()));
    ++fix_count_;
    fix_step_ = delta;
    command("run 1 post no");
  } else {
    command("run 1 pre no post no");
  }
  current_ += delta;
}

double LammpsEnergy::energy_at(const Eigen::Vector3d& d) {
  const Eigen::Vector3d delta = d - current_;
  if (delta.norm() > 0) move_by(delta);
  ++evaluations_;
  if (!use_pe_) return group_group_energy();
  // With intra-slab pairs excluded, pe = interaction energy + pe_offset_.
  void* p = lammps_extract_compute(lmp_, "thermo_pe", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
  if (!p) throw RunError("LAMMPS returned no potential energy");
  return *static_cast<double*>(p) - pe_offset_;
}

}  // namespace oxfric::probe
