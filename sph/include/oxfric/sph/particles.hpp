#pragma once
// Structure-of-arrays particle storage, bodies as contiguous index ranges.
// Owned particles are [0, n_owned); ghosts (copies owned by another rank, for a later MPI
// decomposition) would follow in [n_owned, n_owned + n_ghost). Today n_ghost is 0; loops that
// integrate run over owned particles only, pair loops may read ghosts.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "oxfric/sph/physics.hpp"

namespace oxfric::sph {

// The evolving fields of every particle (one copy at the full step, one at the half step).
struct State {
  std::vector<double> x, y, z, vx, vy, vz, rho, u;
  std::vector<double> sxx, syy, szz, sxy, sxz, syz;  // deviatoric stress S, Pa
  void resize(std::size_t n);
  std::size_t size() const { return x.size(); }
};

// Time derivatives from one evaluation.
struct Rates {
  std::vector<double> ax, ay, az, drho, du;
  std::vector<double> dsxx, dsyy, dszz, dsxy, dsxz, dsyz;
  void resize(std::size_t n);
};

enum class BodyKind : std::uint8_t { slider = 0, substrate = 1 };

struct Body {
  std::string name;  // "slider" or "substrate"
  BodyKind kind = BodyKind::slider;
  std::size_t begin = 0, end = 0;  // particle index range
  bool pt_spring = false;          // eq. (5) acts on its particles
  bool driven = false;             // V_dis = V(t) (slider) rather than 0 (substrate)
  int N_x = 0, N_y = 0, N_z = 0;   // lattice counts, for naming particles (i, j, k)
  std::vector<std::uint32_t> contact;  // indices of its contact layer
  std::size_t size() const { return end - begin; }
};

struct Particles {
  std::size_t n_owned = 0, n_ghost = 0;
  std::vector<double> m;                  // mass, kg
  std::vector<double> x0, y0, z0;         // initial (anchor) positions, m
  std::vector<std::uint8_t> body;         // index into System::bodies
  std::vector<std::uint8_t> fixed;        // held on the body's drive (not integrated)
  std::vector<std::uint8_t> contact;      // in its body's contact layer
  std::vector<std::int32_t> lattice_id;   // i + N_x (j + N_y k) within its body
  State cur, half;
  Rates rates;
  void resize(std::size_t n);
  std::size_t size() const { return m.size(); }
};

// The material of both bodies (one material per run, as in the paper).
struct Material {
  double rho0 = 0;           // kg/m^3
  double shear_modulus = 0;  // Pa
  double bulk_modulus = 0;   // Pa
};

struct System {
  Particles p;
  std::vector<Body> bodies;
  Material material;
  int slider = -1, substrate = -1;  // body indices taking part in the contact relation
  // Describes particle i as "slider particle 123 (i=3, j=4, k=0)".
  std::string describe(std::size_t i) const;
};

}  // namespace oxfric::sph
