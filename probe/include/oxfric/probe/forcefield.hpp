#pragma once
// A Coulomb + 12-6 Lennard-Jones force field read from data/forcefields/*.yaml,
// converted to LAMMPS 'metal' units (eV, Å, e).
#include <map>
#include <string>
#include <vector>

#include "oxfric/common/yaml_reader.hpp"

namespace oxfric::probe {

struct Species {
  std::string element, label;  // element symbol; the force field's own type name
  double charge_e = 0;
  double epsilon_eV = 0;
  double sigma_A = 0;
};

enum class CoulombMethod { cut, dsf, pppm };
const char* to_string(CoulombMethod m);

struct Interaction {
  double lj_cutoff_A = 0;
  CoulombMethod coulomb = CoulombMethod::dsf;
  double coulomb_cutoff_A = 0;
  double dsf_alpha_per_A = 0;   // DSF damping
  double pppm_accuracy = 0;     // relative force accuracy
  double slab_factor = 3.0;     // PPPM slab correction: vacuum multiple of the box height
  bool is_cutoff() const { return coulomb != CoulombMethod::pppm; }
  double max_cutoff() const;
};

struct ForceField {
  std::string path, hash, name, source;
  std::string mixing = "arithmetic";  // Lorentz-Berthelot
  double dielectric = 1.0;
  std::map<std::string, Species> species;  // by element
  Interaction interaction;

  const Species& species_for(const std::string& element, const std::string& context) const;
  // Lorentz-Berthelot (arithmetic) or geometric mixing.
  double epsilon_ij(const Species& a, const Species& b) const;
  double sigma_ij(const Species& a, const Species& b) const;
};

ForceField read_forcefield(const std::string& path);
// Reads an 'interaction' map (used by force fields and by scene overrides).
Interaction read_interaction(const Reader& r, const Interaction* defaults);

}  // namespace oxfric::probe
