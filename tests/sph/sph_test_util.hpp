#pragma once
// Helpers for the sph tests: small systems built from the paper's reference parameters.
#include <string>

#include "oxfric/sph/reference_systems.hpp"
#include "oxfric/sph/run.hpp"
#include "oxfric/sph/scene.hpp"
#include "oxfric/sph/solver.hpp"

namespace sphtest {

// A quiet scene (no progress line) with short run lengths.
inline oxfric::sph::Scene quiet_scene() {
  oxfric::sph::Scene s;
  s.progress = false;
  return s;
}

// Small two-body system of a reference system (slider n x n x nz, substrate m x m x nz).
inline oxfric::sph::RunSetup small_setup(const oxfric::sph::Scene& s, const std::string& sys = "A3000",
                                      int n = 5, int m = 9, int nz = 4) {
  return oxfric::sph::make_setup(oxfric::sph::reference_params_small(sys, n, m, nz), s);
}

}  // namespace sphtest
