#include "oxfric/sph/reference_systems.hpp"

#include <cmath>

#include "oxfric/common/errors.hpp"
#include "oxfric/common/units.hpp"

namespace oxfric::sph {

namespace {
void set_body(coarsegrain::BodyLattice& b, int nx, int ny, int nz, const coarsegrain::Params& p) {
  b.N_x = nx;
  b.N_y = ny;
  b.N_z = nz;
  b.N_CG = static_cast<long>(nx) * ny * nz;
  b.L_x = (nx - 1) * p.spacing_a;
  b.L_y = (ny - 1) * std::abs(p.l_b[1]);
  b.L_z = (nz - 1) * p.spacing_c;
  b.span_x = (nx - 1) * p.spacing_a + (ny - 1) * std::abs(p.l_b[0]);
  b.span_y = (ny - 1) * std::abs(p.l_b[1]);
  b.span_z = (nz - 1) * p.spacing_c;
}
}  // namespace

coarsegrain::Params reference_params(const std::string& name) {
  coarsegrain::Params p;
  if (name.size() != 5 || (name[0] != 'A' && name[0] != 'F'))
    throw InputError("", "system", "unknown reference system '" + name + "'");
  const bool al = name[0] == 'A';
  const int n = std::stoi(name.substr(1));
  if (n != 1000 && n != 1500 && n != 3000)
    throw InputError("", "system", "unknown reference system '" + name + "'");
  p.system = name;
  p.material_name = al ? "alpha-Al2O3" : "alpha-Fe2O3";
  p.formula = al ? "Al2O3" : "Fe2O3";
  p.metal = al ? "Al" : "Fe";
  p.density = {al ? 3970.0 : 5260.0, 0, "kg/m^3", "paper sec. 2.4"};
  p.shear_modulus = {al ? 163.4e9 : 54e9, 0, "Pa", "paper refs. [18], [19]"};
  p.bulk_modulus = {al ? 250e9 : 200e9, 0, "Pa", "literature (sapphire ~250 GPa, hematite ~200 GPa)"};
  p.a = (al ? 4.7589 : 5.038) * 1e-10;
  p.b1 = -0.5 * p.a;
  p.b2 = (al ? 4.121328 : 4.363036) * 1e-10;
  p.c = (al ? 12.991 : 13.772) * 1e-10;
  p.n_x = p.n_y = n;
  p.n_z = 550;
  const double m_metal = al ? 26.9815385 : 55.845, m_o = 15.999;
  p.M_CG = {static_cast<double>(p.n_x) * p.n_y * p.n_z * (12 * m_metal + 18 * m_o) * units::amu, 0,
            "kg", ""};
  p.k_atom_x = {al ? 0.5055 : 0.8380, 0, "eV/A^2", ""};
  p.k_atom_y = {al ? 1.4943 : 0.2769, 0, "eV/A^2", ""};
  p.eV_per_A2_in_N_per_m = units::eV_per_A2_in_N_per_m;
  p.unit_convention = "codata";
  p.K_x = {p.k_atom_x.value * p.eV_per_A2_in_N_per_m / p.n_x, 0, "N/m", ""};
  p.K_y = {p.k_atom_y.value * p.eV_per_A2_in_N_per_m / p.n_y, 0, "N/m", ""};
  p.other_eV_per_A2_in_N_per_m = units::paper_eV_per_A2_in_N_per_m;
  p.other_unit_convention = "paper";
  p.K_x_other = {p.k_atom_x.value * 16.0 / p.n_x, 0, "N/m", ""};
  p.K_y_other = {p.k_atom_y.value * 16.0 / p.n_y, 0, "N/m", ""};
  p.lattice_source = "paper sec. 2.1";
  p.K = {al ? 0.060 : 0.070, 0, "N/m", al ? "Gan et al. [16]" : "Lower et al. [17]"};
  for (int r = 1; r <= 12; ++r) p.K_z.push_back({0.01 * r, 0.01 * r * p.K_x.value});
  p.l_a = {p.n_x * p.a, 0, 0};
  p.l_b = {p.n_x * p.b1, p.n_y * p.b2, 0};
  p.l_c = {0, 0, p.n_z * p.c};
  p.spacing_a = p.n_x * p.a;
  p.spacing_b = std::hypot(p.l_b[0], p.l_b[1]);
  p.spacing_c = p.n_z * p.c;
  p.initial_gap = p.spacing_c;
  const int ns = n == 1000 ? 60 : n == 1500 ? 40 : 20;
  const int nb = n == 1000 ? 150 : n == 1500 ? 100 : 50;
  set_body(p.slider, ns, ns, 10, p);
  set_body(p.substrate, nb, nb, 10, p);
  p.k_source_kind = "preset";
  p.k_source_hash = "none";
  p.k_source_path = "(built in code: oxfric::sph::reference_params)";
  return p;
}

coarsegrain::Params reference_params_small(const std::string& name, int slider_n, int substrate_n,
                                           int n_z) {
  coarsegrain::Params p = reference_params(name);
  set_body(p.slider, slider_n, slider_n, n_z, p);
  set_body(p.substrate, substrate_n, substrate_n, n_z, p);
  return p;
}

}  // namespace oxfric::sph
