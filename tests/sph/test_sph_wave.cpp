// Elastic wave in a free bar: the fundamental longitudinal mode of a bar of length L has
// omega = pi c / L with the bar speed c = sqrt(E / rho), E = 9 K G / (3 K + G), from the EOS
// bulk modulus and the shear modulus. The simulated quarter period must give c within 3 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "oxfric/sph/solver.hpp"

using namespace oxfric::sph;

namespace {
System make_bar(int nx, int ny, int nz, double s, const Material& mat) {
  System sys;
  sys.material = mat;
  Body b;
  b.name = "bar";
  b.N_x = nx;
  b.N_y = ny;
  b.N_z = nz;
  b.begin = 0;
  const std::size_t n = static_cast<std::size_t>(nx) * ny * nz;
  sys.p.resize(n);
  std::size_t i = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int l = 0; l < nx; ++l, ++i) {
        sys.p.cur.x[i] = (l + 0.5) * s;
        sys.p.cur.y[i] = j * s;
        sys.p.cur.z[i] = k * s;
        sys.p.m[i] = mat.rho0 * s * s * s;
        sys.p.lattice_id[i] = static_cast<int>(i);
      }
  b.end = n;
  sys.bodies.push_back(b);
  return sys;
}

double bar_speed(bool correction, double cutoff, double* expect) {
  const Material mat{3970.0, 163.4e9, 250e9};
  const double s = 1e-6;
  const int nx = 80;
  System sys = make_bar(nx, 4, 4, s, mat);
  Model m;
  m.kernel = GaussianKernel(1.2 * s, cutoff);
  m.eos = EosParams{Eos::linear, mat.rho0, mat.bulk_modulus, 0.0, 4};
  m.shear_modulus = mat.shear_modulus;
  m.c_s = longitudinal_sound_speed(mat.bulk_modulus, mat.shear_modulus, mat.rho0);
  m.alpha = m.beta = 0;
  m.gradient_correction = correction;
  m.interface = false;
  m.cfl = 0.1;
  m.speed_guard = 0;
  initialise_state(sys, m);
  const double L = nx * s, v0 = 0.01;
  for (std::size_t i = 0; i < sys.p.size(); ++i) sys.p.cur.vx[i] = v0 * std::cos(kPi * sys.p.cur.x[i] / L);
  Solver sv(std::move(sys), m);
  sv.initialise();
  const double dt = sv.stable_step().dt;
  auto proj = [&] {
    const auto& p = sv.system().p;
    double P = 0;
    for (std::size_t i = 0; i < p.size(); ++i) P += p.m[i] * p.cur.vx[i] * std::cos(kPi * p.x0[i] / L);
    return P;
  };
  double prev = proj(), tprev = 0;
  for (int k = 0; k < 100000; ++k) {
    sv.step(dt);
    const double P = proj();
    if (P <= 0) {  // first zero crossing: a quarter period
      const double tq = tprev + dt * prev / (prev - P);
      const double E = 9 * mat.bulk_modulus * mat.shear_modulus / (3 * mat.bulk_modulus + mat.shear_modulus);
      *expect = std::sqrt(E / mat.rho0);
      return L / (2 * tq);
    }
    prev = P;
    tprev = sv.time();
  }
  return 0;
}
}  // namespace

TEST(SphWave, BarSpeedMatchesElasticModuli) {
  double expect = 0;
  const double c = bar_speed(true, 2.5, &expect);
  std::printf("bar wave speed: simulated %.1f m/s, sqrt(E/rho) = %.1f m/s (%+.2f %%)\n", c, expect,
              100 * (c / expect - 1));
  EXPECT_NEAR(c / expect, 1.0, 0.03);
  double e2 = 0;
  const double c3 = bar_speed(true, 3.0, &e2);
  std::printf("  with cut-off 3.0 h: %.1f m/s (%+.2f %%)\n", c3, 100 * (c3 / e2 - 1));
}
