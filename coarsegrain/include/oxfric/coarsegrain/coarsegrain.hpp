#pragma once
// Stage 2: from the atomistic spring constants k_x, k_y (probe.yaml or a preset) and a
// system description to the coarse-grained parameter set (params.yaml). The formulas are
// those of the paper's sections 2.1, 2.3 and 2.4; docs/coarsegrain.md derives them.
#include <string>
#include <vector>

#include "oxfric/coarsegrain/params.hpp"

namespace oxfric::coarsegrain {

// data/materials/<formula>.yaml (schema oxfric/material). SI units after reading.
struct Material {
  std::string file;
  std::string name, formula, metal;
  int metal_atoms_per_cell = 0, oxygen_atoms_per_cell = 0;  // hexagonal cell
  Quantity metal_mass, oxygen_mass;  // kg
  double a = 0, b1 = 0, b2 = 0, c = 0;  // m
  std::string lattice_source;
  Quantity density;        // kg/m^3
  Quantity shear_modulus;  // Pa
  Quantity bulk_modulus;   // Pa
};

struct BodyCounts {
  int N_x = 0, N_y = 0, N_z = 0;
};

// data/systems/<name>.yaml (schema oxfric/system).
struct SystemSpec {
  std::string file;
  std::string name;
  std::string material;  // formula, names data/materials/<material>.yaml
  int n_x = 0, n_y = 0, n_z = 0;
  BodyCounts slider, substrate;
  Quantity K;  // cantilever (Prandtl-Tomlinson) spring, N/m
  std::vector<double> kz_over_kx;
};

// Atomistic spring constants, from a probe.yaml (one material) or a k preset (several).
struct KEntry {
  std::string name, formula;
  Quantity k_x, k_y;  // eV/A^2
};
struct KSource {
  std::string path, hash;
  std::string kind;  // "probe" or "preset"
  std::vector<KEntry> entries;
  const KEntry* find(const std::string& formula) const;
};

enum class UnitConvention { codata, paper };
// 16.02176634 (CODATA, exact) or 16.0 (the paper's Table 1), N/m per eV/A^2.
double unit_factor(UnitConvention u);
const char* convention_name(UnitConvention u);
UnitConvention parse_convention(const std::string& s);  // InputError("", "--unit-factor", ...)

Material load_material(const std::string& path);
// Looks up <dir>/<formula>.yaml; an unknown formula is an InputError naming the file and
// key that asked for it.
Material load_material_named(const std::string& dir, const std::string& formula,
                             const std::string& asked_by_file, const std::string& asked_by_key);
SystemSpec load_system(const std::string& path);
KSource load_k_source(const std::string& path);

// Finds the k entry for the system's material among the sources; InputError if none
// (e.g. Al2O3 constants given for an Fe2O3 system).
const KEntry& select_k(const std::vector<KSource>& sources, const SystemSpec& sys,
                       const KSource** which = nullptr);

// The whole computation. Pure: no files are read or written.
Params coarse_grain(const SystemSpec& sys, const Material& mat, const KEntry& k,
                    const KSource& source, UnitConvention convention);

// Table 2 convention for the extent of one body (see docs/coarsegrain.md), m.
double table2_L_x(int N_x, int n_x, double a, double b1);
double table2_L_y(int N_y, int n_y, double b2);
double table2_L_z(int N_z, int n_z, double c);

}  // namespace oxfric::coarsegrain
