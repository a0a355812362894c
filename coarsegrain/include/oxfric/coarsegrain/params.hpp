#pragma once
// The coarse-grained parameter set: what 'oxfric coarsegrain' writes to params.yaml
// and 'oxfric sph' reads (schema documented in docs/params.md). SI units throughout.
#include <array>
#include <string>
#include <vector>

namespace oxfric {
struct RunInfo;
}

namespace oxfric::coarsegrain {

inline constexpr const char* kParamsSchema = "oxfric/params";
inline constexpr int kParamsVersion = 1;

struct Quantity {
  double value = 0;
  double error = 0;
  std::string unit;
  std::string source;  // literature source or reason, may be empty
};

struct BodyLattice {
  int N_x = 0, N_y = 0, N_z = 0;  // particle-lattice cells along l_a, l_b, l_c
  long N_CG = 0;                  // N_x N_y N_z
  double L_x = 0, L_y = 0, L_z = 0;  // extents of the particle lattice, m
  // Added by the coarsegrain stage: L_x, L_y, L_z above follow the paper's Table 2
  // convention (L_x = (N_x - 1.5) n_x (a + |b1|), L_y = (N_y - 1.5) n_y b2,
  // L_z = (N_z - 1) n_z c; see docs/coarsegrain.md). span_* is the bounding box of the
  // particle centres r = i l_a + j l_b + k l_c of this body, m.
  double span_x = 0, span_y = 0, span_z = 0;
};

struct KzEntry {
  double kz_over_kx = 0;
  double K_z = 0;  // N/m
};

struct Params {
  std::string system;  // e.g. "A3000"
  // material
  std::string material_name, formula, metal;
  Quantity density;        // kg/m^3
  Quantity shear_modulus;  // Pa
  Quantity bulk_modulus;   // Pa
  double a = 0, b1 = 0, b2 = 0, c = 0;  // atomistic hexagonal cell, m
  // coarse graining
  int n_x = 0, n_y = 0, n_z = 0;
  Quantity M_CG;            // kg
  Quantity k_atom_x, k_atom_y;  // eV/A^2
  Quantity K_x, K_y;        // N/m (series springs: k/n)
  Quantity K;               // Prandtl-Tomlinson spring, N/m
  std::vector<KzEntry> K_z; // one per Kz/Kx ratio
  double eV_per_A2_in_N_per_m = 0;
  std::string unit_convention;  // "codata" or "paper"
  // Added by the coarsegrain stage: the same springs under the other unit convention,
  // for comparison only (the solver uses K_x, K_y above).
  double other_eV_per_A2_in_N_per_m = 0;
  std::string other_unit_convention;
  Quantity K_x_other, K_y_other;  // N/m
  std::string lattice_source;     // where a, b1, b2, c come from
  std::array<double, 3> l_a{}, l_b{}, l_c{};  // particle lattice vectors, m
  double spacing_a = 0, spacing_b = 0, spacing_c = 0;  // |l_a|, |l_b|, |l_c|, m
  double initial_gap = 0;  // m (= |l_c|)
  BodyLattice slider, substrate;
  std::string k_source_path, k_source_hash, k_source_kind;
};

// Reads params.yaml; InputError naming file, key and expected unit on any
// missing, unknown or mis-united key, or a wrong schema/version.
Params read_params(const std::string& path);
// Writes params.yaml atomically.
void write_params(const Params& p, const std::string& path);
// The params.yaml text; with run != nullptr it carries the 'run' provenance map.
std::string params_to_yaml(const Params& p, const RunInfo* run = nullptr);

}  // namespace oxfric::coarsegrain
