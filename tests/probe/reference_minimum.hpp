#pragma once
// The first minimum of the slab-slab energy along z from the direct pair sum
// (probe/src/pair_energy.cpp, no LAMMPS), located by golden section: an independent value for
// the probe's z_min (its scan on a grid, the parabola through the grid minimum).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "oxfric/probe/crystal.hpp"
#include "oxfric/probe/forcefield.hpp"
#include "oxfric/probe/pair_energy.hpp"
#include "oxfric/probe/scene.hpp"
#include "oxfric/probe/slabs.hpp"

namespace oxfric::test {

// Minimum of f on [a, b] by golden section (f unimodal there), to tol.
inline double golden_minimum(const std::function<double(double)>& f, double a, double b, double tol) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double c = b - r * (b - a), d = a + r * (b - a), fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - r * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + r * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

// First minimum of f(g) for g from lo: bracketed on a coarse grid, refined by golden section to tol.
inline double first_minimum(const std::function<double(double)>& f, double lo, double hi, double coarse,
                            double tol = 1e-6) {
  double g0 = lo, e0 = f(lo), g1 = lo + coarse, e1 = f(g1);
  for (double g2 = g1 + coarse; g2 <= hi + 1e-12; g2 += coarse) {
    const double e2 = f(g2);
    if (e1 < e0 && e1 <= e2) return golden_minimum(f, g0, g2, tol);
    g0 = g1, e0 = e1, g1 = g2, e1 = e2;
  }
  ADD_FAILURE() << "no minimum of the reference curve in [" << lo << ", " << hi << "]";
  return lo;
}

// The direct pair sum's first minimum (atom-plane gap, A) for a scene with a cut-off Coulomb
// method, searched from its z_scan.start to its stop; the untrimmed slabs.
inline double direct_sum_first_minimum(const std::string& scene_path) {
  using namespace oxfric::probe;
  const ProbeScene sc = read_probe_scene(scene_path);
  const ForceField ff = read_forcefield(sc.forcefield_path);
  const Interaction in = sc.interaction_override ? read_interaction(*sc.interaction_override, &ff.interaction)
                                                 : ff.interaction;
  SlabOptions o;
  o.reference_gap = sc.z_scan.start;
  o.max_gap = sc.z_scan.stop;
  o.lateral_reach = sc.lateral_half_range;
  const SlabSystem s = build_slabs(read_crystal(sc.cif_path), ff, sc, o);
  const double C = 14.399645;  // LAMMPS metal units' qqr2e, eV A / e^2
  auto E = [&](double g) {
    return direct_interaction_energy(s, ff, in, C, Eigen::Vector3d(0, 0, g - s.reference_gap)).total();
  };
  return first_minimum(E, sc.z_scan.start, sc.z_scan.stop, 0.05);
}

}  // namespace oxfric::test
