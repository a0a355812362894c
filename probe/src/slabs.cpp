#include "oxfric/probe/slabs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "oxfric/common/errors.hpp"

namespace oxfric::probe {

namespace {
double periodic_delta(double d, double L) { return d - L * std::round(d / L); }
}  // namespace

double SlabSystem::nearest_pair_distance(const Eigen::Vector3d& d) const {
  double best = std::numeric_limits<double>::infinity();
  for (long i = 0; i < size(); ++i) {
    if (body[i] != upper) continue;
    const Eigen::Vector3d pi = position[i] + d;
    for (long j = 0; j < size(); ++j) {
      if (body[j] != lower) continue;
      // only atoms near the interface can be nearest
      if (position[j].z() < lower_top_atom - 3.0) continue;
      const double dx = periodic_delta(pi.x() - position[j].x(), box_x);
      const double dy = periodic_delta(pi.y() - position[j].y(), box_y);
      const double dz = pi.z() - position[j].z();
      best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  }
  return best;
}

SlabSystem build_slabs(const Crystal& crystal, const ForceField& ff, const ProbeScene& scene,
                       const SlabOptions& opt) {
  const OrthoCell cell = orthorhombic_cell(crystal);
  SlabSystem s;
  s.species = crystal.elements();
  std::vector<double> q(s.species.size());
  for (std::size_t t = 0; t < s.species.size(); ++t) {
    q[t] = ff.species_for(s.species[t], "crystal " + crystal.path).charge_e;
    for (const auto& site : crystal.sites)
      if (site.element == s.species[t]) {
        s.type_mass_amu.push_back(site.mass_amu);
        break;
      }
  }
  auto type_of = [&](const std::string& el) {
    return static_cast<int>(std::find(s.species.begin(), s.species.end(), el) - s.species.begin());
  };
  const auto& L = scene.lower_cells;
  const auto& U = scene.upper_cells;
  s.box_x = L[0] * cell.lx;
  s.box_y = L[1] * cell.ly;

  // Relative z extremes of one cell's atoms.
  double cell_zmin = 1e300, cell_zmax = -1e300, cell_ozmin = 1e300, cell_ozmax = -1e300;
  for (std::size_t a = 0; a < cell.position.size(); ++a) {
    const double z = cell.position[a].z();
    cell_zmin = std::min(cell_zmin, z);
    cell_zmax = std::max(cell_zmax, z);
    if (cell.element[a] == "O") {
      cell_ozmin = std::min(cell_ozmin, z);
      cell_ozmax = std::max(cell_ozmax, z);
    }
  }
  const bool has_oxygen = cell_ozmin < 1e299;
  s.lower_top_face = L[2] * cell.lz;
  s.lower_top_atom = (L[2] - 1) * cell.lz + cell_zmax;
  s.lower_top_oxygen = has_oxygen ? (L[2] - 1) * cell.lz + cell_ozmax : s.lower_top_atom;
  s.reference_gap = opt.reference_gap;
  s.upper_bottom_face = s.lower_top_atom + opt.reference_gap - cell_zmin;
  s.upper_bottom_atom = s.lower_top_atom + opt.reference_gap;
  s.upper_bottom_oxygen = has_oxygen ? s.upper_bottom_face + cell_ozmin : s.upper_bottom_atom;
  // The upper object starts at whole-cell offsets, so its registry is the bulk one.
  const int ox = (L[0] - U[0]) / 2, oy = (L[1] - U[1]) / 2;
  const double ux0 = ox * cell.lx, ux1 = (ox + U[0]) * cell.lx;
  const double uy0 = oy * cell.ly, uy1 = (oy + U[1]) * cell.ly;

  const bool trim = opt.trim_cutoff > 0;
  const double reach = opt.trim_cutoff + opt.lateral_reach;
  const bool trim_x = trim && (ux1 - ux0) + 2 * reach < s.box_x;
  const bool trim_y = trim && (uy1 - uy0) + 2 * reach < s.box_y;
  // Lowest upper atom is at lower_top_atom + smallest gap; the scan never comes closer.
  const double z_keep = s.lower_top_atom + opt.reference_gap - opt.trim_cutoff;
  auto outside = [](double v, double lo, double hi, double r, double Lp) {
    // periodic distance from v to the interval [lo, hi]
    if (v >= lo && v <= hi) return false;
    double d1 = std::abs(periodic_delta(v - lo, Lp)), d2 = std::abs(periodic_delta(v - hi, Lp));
    return std::min(d1, d2) > r;
  };

  auto add_atom = [&](const Eigen::Vector3d& r, const std::string& element, Body b) {
    const int t = type_of(element);
    s.position.push_back(r);
    s.type.push_back(t + 1);
    s.body.push_back(b);
    s.charge.push_back(q[t]);
    ++(b == lower ? s.lower_atoms : s.upper_atoms);
  };

  for (int k = 0; k < L[2]; ++k)
    for (int j = 0; j < L[1]; ++j)
      for (int i = 0; i < L[0]; ++i)
        for (std::size_t a = 0; a < cell.position.size(); ++a) {
          Eigen::Vector3d r = cell.position[a] + Eigen::Vector3d(i * cell.lx, j * cell.ly, k * cell.lz);
          ++s.lower_atoms_full;
          if (trim && (r.z() < z_keep || (trim_x && outside(r.x(), ux0, ux1, reach, s.box_x)) ||
                       (trim_y && outside(r.y(), uy0, uy1, reach, s.box_y))))
            continue;
          add_atom(r, cell.element[a], lower);
        }
  for (int k = 0; k < U[2]; ++k)
    for (int j = 0; j < U[1]; ++j)
      for (int i = 0; i < U[0]; ++i)
        for (std::size_t a = 0; a < cell.position.size(); ++a) {
          Eigen::Vector3d r = cell.position[a] +
                              Eigen::Vector3d((ox + i) * cell.lx, (oy + j) * cell.ly,
                                              s.upper_bottom_face + k * cell.lz);
          add_atom(r, cell.element[a], upper);
        }
  s.upper_surface_hex_cells = 2 * U[0] * U[1];
  s.box_zlo = std::min(0.0, z_keep) - 2.0;
  s.box_zhi = s.upper_bottom_face + U[2] * cell.lz + (opt.max_gap - opt.reference_gap) + 2.0;
  return s;
}

}  // namespace oxfric::probe
