#pragma once
// The slab-slab interaction energy computed by LAMMPS, in-process through its C
// library API (library.h). The upper object is placed rigidly with 'fix move variable'
// (every upper atom at its stored position + d, exactly: the position does not depend
// on the points evaluated before) and each point is one 'run 1 pre no post no' (a fresh
// 'run 0' per point costs 2-3x more, and 'displace_atoms' + 'run 0 pre no' returns a stale
// energy). The neighbour lists are rebuilt by a rule of the displacements alone (when the
// upper object has moved by more than kRebuildSkinFraction x the skin since the last build)
// and LAMMPS never sorts the atoms, so the energy of a point depends only on the points
// before it through that rule: a resumed scan (skip_to) gives the straight scan's energies
// bitwise on one rank (docs/probe.md "State on disk").
//
// Debian's LAMMPS is built without C++ exceptions: any LAMMPS error ends the
// process. Every input is validated before it gets here, and the LAMMPS log
// file keeps LAMMPS's own message.
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "oxfric/probe/forcefield.hpp"
#include "oxfric/probe/slabs.hpp"

namespace oxfric::probe {

// Initialises MPI if nobody has (and finalises it at exit). Returns the rank.
int ensure_mpi();
int mpi_size();

// The LAMMPS pair styles a form is mapped onto.
std::vector<std::string> lammps_pair_styles(PairForm f);
// The pair_style / pair_coeff commands for a version-2 force field on this system.
std::vector<std::string> pair_setup_commands(const SlabSystem& s, const ForceField& ff,
                                             const Interaction& in);
// InputError (naming the force field and the pair) if this LAMMPS build lacks a pair
// style a form needs. Runs a throw-away LAMMPS instance; call before writing anything.
void check_lammps_styles(const ForceField& ff);

// The neighbour lists are rebuilt when the upper object has moved by more than this share of
// the skin since the last build. The lower slab does not move, so every pair distance has
// changed by at most the displacement: any share below 1 keeps every pair within the cut-off
// in the list; 0.5 is LAMMPS's own trigger (half the skin per atom).
constexpr double kRebuildSkinFraction = 0.5;

// The stop signal (signals.hpp) agreed by every MPI rank: 0, or the largest signal number any
// rank has received. Collective: every rank calls it at the same point.
int stop_signal_all_ranks();
// Rank 0's string on every rank (collective).
std::string broadcast_string(const std::string& s);

struct EngineOptions {
  std::string log_path;       // LAMMPS log file ("none" for no log)
  bool log_append = false;    // append to log_path (a resumed probe) instead of replacing it
  double neighbor_skin = 2.0; // Å
  // Exclude intra-slab pairs from the neighbour lists (their energy is constant for
  // rigid slabs). Only valid with cut-off Coulomb; refused for PPPM.
  bool exclude_intra = true;
};

class LammpsEnergy {
 public:
  LammpsEnergy(const SlabSystem& system, const ForceField& ff, const Interaction& in,
               const EngineOptions& opt);
  ~LammpsEnergy();
  LammpsEnergy(const LammpsEnergy&) = delete;
  LammpsEnergy& operator=(const LammpsEnergy&) = delete;

  // Interaction energy (eV) with the upper object displaced by d (Å) from its
  // stored position.
  double energy_at(const Eigen::Vector3d& d);
  // A point whose energy is known (a resumed scan): advances the position and the rebuild
  // rule as energy_at(d) would, without LAMMPS; the next energy_at restores the neighbour
  // lists of the straight scan first (one extra evaluation, counted in sync_evaluations()).
  void skip_to(const Eigen::Vector3d& d);
  // Energy through 'compute group/group' at the current position (slower; a
  // cross-check, and the energy used with PPPM). Not available with DSF.
  double group_group_energy();

  int version() const;
  double coulomb_constant() const;  // LAMMPS's qqr2e
  long evaluations() const { return evaluations_; }  // energy_at + skip_to calls
  long computed() const { return computed_; }        // energy_at calls
  long sync_evaluations() const { return syncs_; }
  double pe_offset() const { return pe_offset_; }

 private:
  void command(const std::string& c);
  void place(const Eigen::Vector3d& d, bool rebuild);  // upper object at d, one step
  double read_energy();
  void advance(const Eigen::Vector3d& d);  // the position and the rebuild rule, no LAMMPS
  void* lmp_ = nullptr;
  Interaction in_;
  Eigen::Vector3d current_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d built_at_ = Eigen::Vector3d::Zero();         // last rebuild by the rule
  Eigen::Vector3d lammps_built_at_ = Eigen::Vector3d::Zero();  // where LAMMPS's lists are from
  Eigen::Vector3d lammps_at_ = Eigen::Vector3d::Zero();        // where LAMMPS's upper object is
  double skin_ = 2.0;
  bool use_pe_ = true;
  bool has_group_group_ = false;
  double pe_offset_ = 0;  // constant part of pe (DSF self energy)
  long evaluations_ = 0, computed_ = 0, syncs_ = 0;
};

}  // namespace oxfric::probe
