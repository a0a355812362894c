#include "oxfric/probe/forcefield.hpp"

#include <cmath>

#include "oxfric/common/errors.hpp"
#include "oxfric/common/hash.hpp"
#include "oxfric/common/units.hpp"

namespace oxfric::probe {

const char* to_string(CoulombMethod m) {
  switch (m) {
    case CoulombMethod::cut: return "cut";
    case CoulombMethod::dsf: return "dsf";
    case CoulombMethod::pppm: return "pppm";
  }
  return "?";
}

double Interaction::max_cutoff() const { return std::max(lj_cutoff_A, coulomb_cutoff_A); }

const Species& ForceField::species_for(const std::string& element,
                                       const std::string& context) const {
  auto it = species.find(element);
  if (it == species.end())
    throw InputError(path, "species." + element,
                     "force field '" + name + "' has no entry for element " + element +
                         " (needed by " + context + ")");
  return it->second;
}

double ForceField::epsilon_ij(const Species& a, const Species& b) const {
  return std::sqrt(a.epsilon_eV * b.epsilon_eV);
}

double ForceField::sigma_ij(const Species& a, const Species& b) const {
  return mixing == "arithmetic" ? 0.5 * (a.sigma_A + b.sigma_A) : std::sqrt(a.sigma_A * b.sigma_A);
}

Interaction read_interaction(const Reader& r, const Interaction* defaults) {
  Interaction in = defaults ? *defaults : Interaction{};
  if (r.has("lj_cutoff") || !defaults) in.lj_cutoff_A = r.positive("lj_cutoff");
  if (r.has("coulomb") || !defaults) {
    Reader c = r.map("coulomb");
    std::string m = c.choice("method", {"cut", "dsf", "pppm"});
    in.coulomb = m == "cut" ? CoulombMethod::cut : m == "dsf" ? CoulombMethod::dsf
                                                               : CoulombMethod::pppm;
    in.coulomb_cutoff_A = c.positive("cutoff");
    if (in.coulomb == CoulombMethod::dsf) in.dsf_alpha_per_A = c.positive("alpha");
    if (in.coulomb == CoulombMethod::pppm) {
      in.pppm_accuracy = c.positive("accuracy");
      in.slab_factor = c.number_or("slab_factor", 3.0);
      if (in.slab_factor < 2.0) c.fail("slab_factor", "must be >= 2 (LAMMPS kspace_modify slab)");
    }
    c.allow("note");
    c.reject_unknown();
  }
  r.allow("note");
  r.reject_unknown();
  return in;
}

ForceField read_forcefield(const std::string& path) {
  YamlFile f = load_yaml_file(path);
  Reader r = Reader::root(f);
  std::string schema = r.string("schema");
  if (schema != "oxfric/forcefield")
    r.fail("schema", "expected 'oxfric/forcefield', got '" + schema + "'");
  if (r.integer("version") != 1) r.fail("version", "only version 1 is understood");
  ForceField ff;
  ff.path = path;
  ff.hash = oxfric::content_hash(f.content);
  ff.name = r.string("name");
  ff.source = r.string("source");
  ff.mixing = r.choice_or("mixing", {"arithmetic", "geometric"}, "arithmetic");
  ff.dielectric = r.has("dielectric") ? r.positive("dielectric") : 1.0;

  Reader u = r.map("units");
  const std::string eps_unit = u.choice("epsilon", {"kcal/mol", "eV"});
  u.choice("charge", {"e"});
  u.choice("distance", {"A"});
  u.reject_unknown();
  const double eps_factor = eps_unit == "eV" ? 1.0 : units::kcal_per_mol_in_eV;

  Reader sp = r.map("species");
  for (const std::string& el : sp.keys()) {
    Reader s = sp.map(el);
    Species x;
    x.element = el;
    x.label = s.string_or("type", el);
    x.charge_e = s.number("charge");
    x.epsilon_eV = s.non_negative("epsilon") * eps_factor;
    const bool has_sigma = s.has("sigma"), has_r0 = s.has("R0");
    if (has_sigma == has_r0) s.fail("sigma", "give exactly one of 'sigma' or 'R0' (R0 = 2^(1/6) sigma)");
    x.sigma_A = has_sigma ? s.positive("sigma") : s.positive("R0") / std::pow(2.0, 1.0 / 6.0);
    s.allow("note");
    s.reject_unknown();
    ff.species[el] = x;
  }
  if (ff.species.empty()) sp.fail("", "no species");
  ff.interaction = read_interaction(r.map("interaction"), nullptr);
  r.allow("note");
  r.reject_unknown();
  return ff;
}

}  // namespace oxfric::probe
