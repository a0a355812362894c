// Elastic waves, against the elastic moduli.
//
// 1. Bulk waves (BulkLongitudinalAndShearWaveSpeeds): a standing plane wave v = v0 sin(k x) e
//    (e = x: longitudinal, e = y: shear) in the interior of a cubic block. Far enough from the
//    free faces (more than the distance a signal travels plus the kernel range) the particles
//    do not know about the faces during the measured time, and the standing wave oscillates as
//    cos(omega t). The scheme's dispersion relation on a lattice is, for a particle with a full
//    neighbourhood (docs/sph.md):
//        omega^2 = c^2 k^2 S(k)^2 / S(0)           (momentum equation uncorrected, default)
//        omega^2 = c^2 k^2 (S(k) / S(0))^2         (momentum_correction: L also in eq. 2)
//    with c^2 = (K + 4G/3) / rho0 (longitudinal) or G / rho0 (shear) and S(k) the kernel-gradient
//    moment sum_j V_j (-dW/dr / r) d_x sin(k d_x) / k over the lattice neighbours (S(0) =
//    sum V (-dW/dr / r) d_x^2, which is the moment M_xx of the correction matrix). The
//    corrected velocity gradient (stress rate, continuity) carries S(k)/S(0), the uncorrected
//    momentum equation S(k). S is computed here from the lattice and a kernel written here, and
//    compared with the continuum integral of the truncated kernel (printed). The measured omega
//    must match to kBulkTol in omega^2, which a 2 % error in K (1.07 % in c_L^2) or in G
//    (0.93 % in c_L^2, 2 % in c_T^2) breaks.
// 2. The free bar (BarSpeedMatchesElasticModuli): the fundamental longitudinal mode of a bar of
//    length L has omega = pi c / L with the bar speed c = sqrt(E / rho), E = 9 K G / (3 K + G);
//    the bar is thin (4 x 4 particles), every particle is within the kernel range of a free
//    surface, so this checks the free-surface mode to the tolerance below, not the moduli (E
//    barely depends on K: a 2 % change in K moves c by 0.2 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sph_test_util.hpp"

using namespace oxfric::sph;
using sphtest::kPiT;
using sphtest::lattice_moment;
using sphtest::continuum_moment;

namespace {

// The paper's Al2O3 moduli (data/materials: K 251 GPa); the test's own numbers.
const Material kMat{3970.0, 163.4e9, 251e9};

Model elastic_model(double s, double h_factor, double cutoff, bool momentum_correction, double cfl) {
  Model m;
  m.kernel = GaussianKernel(h_factor * s, cutoff);
  m.eos = EosParams{Eos::linear, kMat.rho0, kMat.bulk_modulus, 0.0, 4};
  m.shear_modulus = kMat.shear_modulus;
  m.c_s = longitudinal_sound_speed(kMat.bulk_modulus, kMat.shear_modulus, kMat.rho0);
  m.alpha = m.beta = 0;
  m.gradient_correction = true;
  m.momentum_correction = momentum_correction;
  m.correction_interval = 1;
  m.interface = false;
  m.cfl = cfl;
  m.speed_guard = 0;
  return m;
}

constexpr double kHFactor = 1.25;

struct BulkWave {
  double omega2 = 0, predicted = 0, continuum = 0;
};

// Standing wave along x with polarisation e (0 = x, 1 = y) in an nx x ny x ny block.
BulkWave bulk_wave(int polarisation, bool momentum_correction) {
  // h = 1.25 s: no lattice shell at the cut-off radius 3.125 s (with 1.2 s the shell r = 3 s sits on
  // it, and round-off decides which of its pairs count)
  const double s = 1e-6, cutoff = 2.5, h = kHFactor * s, rc = cutoff * h;
  const int nx = 36, ny = 18;
  const double lambda = 16 * s, k = 2 * kPiT / lambda;
  // kernel range plus what a signal travels in the measured time (below): the measured core
  const double margin = 8.0 * s;
  System sys = sphtest::make_block(nx, ny, ny, s, kMat);
  Model m = elastic_model(s, kHFactor, cutoff, momentum_correction, 0.1);
  initialise_state(sys, m);
  const double x_mid = 0.5 * nx * s, v0 = 1e-3;
  for (std::size_t i = 0; i < sys.p.size(); ++i) {
    const double v = v0 * std::sin(k * (sys.p.cur.x[i] - x_mid));
    (polarisation == 0 ? sys.p.cur.vx : sys.p.cur.vy)[i] = v;
  }
  Solver sv(std::move(sys), m);
  sv.initialise();
  const auto& p = sv.system().p;
  std::vector<std::size_t> core;
  const double lo = margin - 1e-9 * s, hi_x = (nx - 1) * s - margin, hi_y = (ny - 1) * s - margin;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x0[i] > lo && p.x0[i] < hi_x + 1e-9 * s && p.y0[i] > lo && p.y0[i] < hi_y + 1e-9 * s &&
        p.z0[i] > lo && p.z0[i] < hi_y + 1e-9 * s)
      core.push_back(i);
  auto proj = [&] {
    double P = 0;
    for (std::size_t i : core)
      P += (polarisation == 0 ? p.cur.vx : p.cur.vy)[i] * std::sin(k * (p.x0[i] - x_mid));
    return P;
  };
  const double c2 = polarisation == 0 ? (kMat.bulk_modulus + 4 * kMat.shear_modulus / 3) / kMat.rho0
                                      : kMat.shear_modulus / kMat.rho0;
  const double S0 = lattice_moment(0, s, h, rc), Sk = lattice_moment(k, s, h, rc);
  BulkWave w;
  w.predicted = c2 * k * k * (momentum_correction ? Sk * Sk / (S0 * S0) : Sk * Sk / S0);
  const double C0 = continuum_moment(0, cutoff), Ck = continuum_moment(k * h, cutoff);
  w.continuum = c2 * k * k * (momentum_correction ? Ck * Ck / (C0 * C0) : Ck * Ck / C0);
  // run to omega t ~ pi / 4: a signal from a face travels c_L t ~ 2 s, the core is 8 s inside
  const double t_end = 0.25 * kPiT / std::sqrt(w.predicted);
  const double P0 = proj();
  const long n = static_cast<long>(std::ceil(t_end / sv.stable_step().dt));
  const double dt = t_end / static_cast<double>(n);
  for (long j = 0; j < n; ++j) sv.step(dt);
  const double wt = std::acos(proj() / P0);
  w.omega2 = wt * wt / (sv.time() * sv.time());
  std::printf("bulk %s wave (lambda 16 s, kh %.3f, %s, %zu core particles, %ld steps): omega^2 / "
              "(c^2 k^2) = %.5f; predicted (lattice) %.5f, (continuum) %.5f; S(0) = %.5f\n",
              polarisation == 0 ? "longitudinal" : "shear", k * h,
              momentum_correction ? "momentum correction" : "default", core.size(), n,
              w.omega2 / (c2 * k * k), w.predicted / (c2 * k * k), w.continuum / (c2 * k * k), S0);
  return w;
}

// Stated tolerance on omega^2 (relative). Measured (h = 1.25 s, lambda = 16 s, cfl 0.1):
// longitudinal +1.9e-3, shear +0.7e-3 (default), +1.7e-3 / +0.6e-3 (momentum correction), about
// the explicit midpoint scheme's (omega dt)^2 / 3 with 16 and 27 steps per eighth period. A 2 %
// error in K moves c_L^2 by 1.07 %, in G c_L^2 by 0.93 % and c_T^2 by 2 %: all outside.
constexpr double kBulkTol = 5e-3;

double bar_speed(bool correction, double cutoff, double* expect) {
  const double s = 1e-6;
  const int nx = 80;
  System sys = sphtest::make_block(nx, 4, 4, s, kMat);
  Model m = elastic_model(s, 1.2, cutoff, false, 0.1);
  m.gradient_correction = correction;
  m.correction_interval = 10;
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
      const double K = kMat.bulk_modulus, G = kMat.shear_modulus;
      const double E = 9 * K * G / (3 * K + G);
      *expect = std::sqrt(E / kMat.rho0);
      return L / (2 * tq);
    }
    prev = P;
    tprev = sv.time();
  }
  return 0;
}
}  // namespace

TEST(SphWave, BulkLongitudinalAndShearWaveSpeeds) {
  for (int pol : {0, 1}) {
    const BulkWave w = bulk_wave(pol, false);
    EXPECT_NEAR(w.omega2 / w.predicted, 1.0, kBulkTol) << (pol ? "shear" : "longitudinal");
    // the lattice sum is close to the continuum integral of the truncated kernel (the smooth
    // part differs by ~exp(-pi^2 h^2 / s^2) ~ 1e-7; the kernel's jump at the cut-off makes the
    // shells near it count unevenly: measured 5.6e-3 for h = 1.25 s)
    EXPECT_NEAR(w.predicted / w.continuum, 1.0, 1e-2);
  }
}

TEST(SphWave, MomentumCorrectionRemovesTheTruncationFactor) {
  // With L also in the momentum equation the bulk operator loses the factor S(0) (1.127 on this
  // lattice, 1.113 in the continuum for the 2.5 h cut-off): omega^2 = c^2 k^2 (S(k)/S(0))^2,
  // 0.955 c^2 k^2 at kh = 0.49 instead of the default's 1.076 (bulk waves ~4 % fast).
  const BulkWave w = bulk_wave(0, true);  // longitudinal (the shear wave agrees alike: 6e-4)
  EXPECT_NEAR(w.omega2 / w.predicted, 1.0, kBulkTol);
}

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
