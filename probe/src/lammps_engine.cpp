#include "oxfric/probe/lammps_engine.hpp"

#include <mpi.h>
#include <lammps/library.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "oxfric/common/errors.hpp"
#include "oxfric/common/format.hpp"
#include "oxfric/common/log.hpp"
#include "oxfric/common/signals.hpp"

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

int stop_signal_all_ranks() {
  int s = stop_signal();
  if (mpi_size() > 1) MPI_Allreduce(MPI_IN_PLACE, &s, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return s;
}

std::string broadcast_string(const std::string& s) {
  if (mpi_size() == 1) return s;
  long n = static_cast<long>(s.size());
  MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  std::string r = s;
  r.resize(static_cast<std::size_t>(n));
  MPI_Bcast(r.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return r;
}

namespace {
std::string num(double v) { return format_number(v, 15); }

std::string coulomb_substyle(const Interaction& in) {
  switch (in.coulomb) {
    case CoulombMethod::cut: return "coul/cut " + num(in.coulomb_cutoff_A);
    case CoulombMethod::dsf: return "coul/dsf " + num(in.dsf_alpha_per_A) + " " + num(in.coulomb_cutoff_A);
    case CoulombMethod::pppm: return "coul/long " + num(in.coulomb_cutoff_A);
  }
  return "";
}

// The terms between the system's types: (type_i, type_j, term), type_i <= type_j, 1-based.
struct TypedTerm {
  int ti, tj;
  const PairTerm* term;
};
std::vector<TypedTerm> typed_terms(const SlabSystem& s, const ForceField& ff) {
  std::vector<TypedTerm> out;
  const int n = static_cast<int>(s.species.size());
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j)
      for (const PairTerm* t : ff.terms(s.species[i], s.species[j])) out.push_back({i + 1, j + 1, t});
  return out;
}
}  // namespace

std::vector<std::string> lammps_pair_styles(PairForm f) {
  switch (f) {
    case PairForm::lj: return {"lj/cut"};
    case PairForm::buckingham: return {"born"};
    case PairForm::morse_r12: return {"morse", "lennard/mdf"};
  }
  return {};
}

std::vector<std::string> pair_setup_commands(const SlabSystem& s, const ForceField& ff,
                                             const Interaction& in) {
  const auto terms = typed_terms(s, ff);
  bool used[3] = {false, false, false};
  for (const auto& t : terms) used[static_cast<int>(t.term->form)] = true;
  const std::string rc = num(in.lj_cutoff_A);
  std::string style = "pair_style hybrid/overlay";
  if (used[static_cast<int>(PairForm::lj)]) style += " lj/cut " + rc;
  if (used[static_cast<int>(PairForm::buckingham)]) style += " born " + rc;
  if (used[static_cast<int>(PairForm::morse_r12)])
    style += " morse " + rc + " lennard/mdf " + num(in.lj_cutoff_A - kR12TaperWidthA) + " " + rc;
  style += " " + coulomb_substyle(in);
  std::vector<std::string> c = {style};
  const std::string coul = in.coulomb == CoulombMethod::cut   ? "coul/cut"
                           : in.coulomb == CoulombMethod::dsf ? "coul/dsf"
                                                              : "coul/long";
  c.push_back("pair_coeff * * " + coul);
  for (const auto& t : terms) {
    const std::string ij = "pair_coeff " + std::to_string(t.ti) + " " + std::to_string(t.tj) + " ";
    const PairTerm& p = *t.term;
    switch (p.form) {
      case PairForm::lj:
        c.push_back(ij + "lj/cut " + num(p.epsilon_eV) + " " + num(p.sigma_A));
        break;
      case PairForm::buckingham:  // born: A exp((sigma - r)/rho) - C/r^6 + D/r^8, D = 0
        c.push_back(ij + "born " + num(p.A_eV) + " " + num(p.rho_A) + " " + num(p.sigma_A) + " " +
                    num(p.C_eVA6) + " 0");
        break;
      case PairForm::morse_r12:  // lennard/mdf: A/r^12 - B/r^6, B = 0
        c.push_back(ij + "morse " + num(p.D_eV) + " " + num(p.alpha_per_A) + " " + num(p.r0_A));
        c.push_back(ij + "lennard/mdf " + num(p.C12_eVA12) + " 0");
        break;
    }
  }
  return c;
}

void check_lammps_styles(const ForceField& ff) {
  ensure_mpi();
  std::vector<std::string> args = {"oxfric", "-screen", "none", "-log", "none", "-nocite"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  void* lmp = lammps_open(static_cast<int>(argv.size()), argv.data(), MPI_COMM_WORLD, nullptr);
  if (!lmp) throw RunError("could not create a LAMMPS instance");
  std::string missing_key, missing_style, form;
  auto need = [&](const std::string& style, const std::string& key, const std::string& f) {
    if (missing_style.empty() && !lammps_has_style(lmp, "pair", style.c_str())) {
      missing_style = style;
      missing_key = key;
      form = f;
    }
  };
  if (ff.mixed_lj()) {
    for (const char* st : {"lj/cut/coul/cut", "lj/cut/coul/dsf", "lj/cut/coul/long"}) need(st, "species", "lj");
  } else {
    need("hybrid/overlay", "pairs", "any");
    for (const char* st : {"coul/cut", "coul/dsf", "coul/long"}) need(st, "interaction.coulomb", "coulomb");
    for (const PairTerm& p : ff.pairs)
      for (const std::string& st : lammps_pair_styles(p.form))
        need(st, "pairs." + p.a + "-" + p.b + ".form", to_string(p.form));
  }
  lammps_close(lmp);
  if (!missing_style.empty())
    throw InputError(ff.path, missing_key,
                     "this LAMMPS build has no pair style '" + missing_style + "', needed for the form '" +
                         form + "' (see 'lmp -h' for the styles it has)");
}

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
  const bool append = opt.log_append && opt.log_path != "none";
  std::vector<std::string> args = {"oxfric", "-screen", "none", "-log", append ? "none" : opt.log_path, "-nocite"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  lmp_ = lammps_open(static_cast<int>(argv.size()), argv.data(), MPI_COMM_WORLD, nullptr);
  if (!lmp_) throw RunError("could not create a LAMMPS instance");
  if (append) command("log " + opt.log_path + " append");
  skin_ = opt.neighbor_skin;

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

  if (ff.mixed_lj()) {
    // Version 1 (Lennard-Jones per species with a mixing rule): one combined style.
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
  } else {
    // Version 2: each pair's form through its own sub-style, overlaid with the Coulomb one.
    for (const std::string& c : pair_setup_commands(s, ff, in)) command(c);
  }
  if (in.coulomb == CoulombMethod::pppm) {
    command("kspace_style pppm " + num(in.pppm_accuracy));
    command("kspace_modify slab " + num(in.slab_factor));
  }
  command("neighbor " + num(opt.neighbor_skin) + " bin");
  // Rebuilds by our rule only (move_to): none during a run unless asked for ('once no').
  command("neigh_modify every 1 delay 0 check no once yes");
  // No spatial sort: the atoms stay in the order they were created, whatever came before.
  command("atom_modify sort 0 0.0");
  if (opt.exclude_intra) {
    command("neigh_modify exclude group lower lower");
    command("neigh_modify exclude group upper upper");
  }
  use_pe_ = opt.exclude_intra;
  // lj/cut/coul/dsf has no single() in this LAMMPS, so compute group/group cannot use it;
  // the hybrid/overlay sub-styles (coul/dsf included) all have one.
  has_group_group_ = in.coulomb != CoulombMethod::dsf || !ff.mixed_lj();
  if (has_group_group_)
    command(std::string("compute inter lower group/group upper pair yes kspace ") +
            (in.coulomb == CoulombMethod::pppm ? "yes" : "no"));
  // The upper object at its stored position + (ox_dx, ox_dy, ox_dz), exactly.
  for (const char* v : {"ox_dx", "ox_dy", "ox_dz"}) command(std::string("variable ") + v + " equal 0");
  command("fix move_upper upper move variable v_ox_dx v_ox_dy v_ox_dz NULL NULL NULL");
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

namespace {
std::string exact(double v) {  // round-trips: LAMMPS reads the same double back
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
}  // namespace

void LammpsEnergy::place(const Eigen::Vector3d& d, bool rebuild) {
  command("variable ox_dx equal " + exact(d.x()));
  command("variable ox_dy equal " + exact(d.y()));
  command("variable ox_dz equal " + exact(d.z()));
  if (rebuild) command("neigh_modify once no");
  command("run 1 pre no post no");
  if (rebuild) command("neigh_modify once yes");
  if (rebuild) lammps_built_at_ = d;
  lammps_at_ = d;
}

double LammpsEnergy::read_energy() {
  if (!use_pe_) return group_group_energy();
  // With intra-slab pairs excluded, pe = interaction energy + pe_offset_.
  void* p = lammps_extract_compute(lmp_, "thermo_pe", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
  if (!p) throw RunError("LAMMPS returned no potential energy");
  return *static_cast<double*>(p) - pe_offset_;
}

void LammpsEnergy::advance(const Eigen::Vector3d& d) {
  if (d == current_) return;
  if ((d - built_at_).norm() > kRebuildSkinFraction * skin_) built_at_ = d;
  current_ = d;
}

void LammpsEnergy::skip_to(const Eigen::Vector3d& d) {
  ++evaluations_;
  advance(d);
}

double LammpsEnergy::energy_at(const Eigen::Vector3d& d) {
  ++evaluations_;
  ++computed_;
  advance(d);
  if (lammps_built_at_ != built_at_) {
    if (built_at_ != current_) {
      // after skip_to: the straight scan's lists were built at built_at_ (and so were its
      // ghosts and, on the first energy after the build, the occasional list of group/group)
      place(built_at_, true);
      read_energy();
      ++syncs_;
      place(current_, false);
    } else {
      place(current_, true);
    }
  } else if (lammps_at_ != current_) {
    place(current_, false);
  }  // else the same point again: the energy of the last step
  return read_energy();
}

}  // namespace oxfric::probe
