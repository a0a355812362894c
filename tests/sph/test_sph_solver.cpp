// Physics of the solver: gradients, rigid motion, conservation, analytic spring/damper, threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sph_test_util.hpp"

using namespace oxfric::sph;

namespace {

double body_mean_abs(const Solver& s) {
  const auto& p = s.system().p;
  double m = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    m += p.m[i] * std::sqrt(p.cur.vx[i] * p.cur.vx[i] + p.cur.vy[i] * p.cur.vy[i] +
                            p.cur.vz[i] * p.cur.vz[i]);
  return m;
}

// Sets v = v0 + A r (A row-major) on every particle and re-evaluates the rates.
void set_linear_field(Solver& s, const double A[3][3], Vec3 v0) {
  auto& c = s.system().p.cur;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double r[3] = {c.x[i], c.y[i], c.z[i]};
    c.vx[i] = v0.x + A[0][0] * r[0] + A[0][1] * r[1] + A[0][2] * r[2];
    c.vy[i] = v0.y + A[1][0] * r[0] + A[1][1] * r[1] + A[1][2] * r[2];
    c.vz[i] = v0.z + A[2][0] * r[0] + A[2][1] * r[1] + A[2][2] * r[2];
  }
  s.initialise();
}

RunSetup quiet_small(Scene sc, int n = 5, int m = 9, int nz = 4, const std::string& sys = "A3000") {
  return sphtest::small_setup(sc, sys, n, m, nz);
}

}  // namespace

TEST(SphSolver, LinearVelocityFieldGivesExactGradient) {
  Scene sc = sphtest::quiet_scene();
  sc.background_pressure = 0;
  RunSetup st = quiet_small(sc);
  Solver s(std::move(st.system), st.model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1e4, 1e4);
  double A[3][3];
  for (auto& row : A)
    for (double& a : row) a = U(rng);
  set_linear_field(s, A, {1, 2, 3});
  const auto& p = s.system().p;
  const double mu = s.model().shear_modulus, rho0 = s.system().material.rho0;
  const double tr = A[0][0] + A[1][1] + A[2][2];
  const double scale = 2 * mu * 1e4;
  ASSERT_EQ(s.counters().singular_corrections, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {  // every particle, surfaces included
    EXPECT_NEAR(p.rates.dsxx[i], 2 * mu * (A[0][0] - tr / 3), 1e-9 * scale) << i;
    EXPECT_NEAR(p.rates.dszz[i], 2 * mu * (A[2][2] - tr / 3), 1e-9 * scale) << i;
    EXPECT_NEAR(p.rates.dsxy[i], mu * (A[0][1] + A[1][0]), 1e-9 * scale) << i;
    EXPECT_NEAR(p.rates.dsyz[i], mu * (A[1][2] + A[2][1]), 1e-9 * scale) << i;
    EXPECT_NEAR(p.rates.drho[i], -rho0 * tr, 1e-9 * rho0 * 1e4) << i;
  }
}

TEST(SphSolver, UncorrectedGradientIsExactOnlyApproximately) {
  // Without the correction the plain SPH gradient of a linear field is off: report how much.
  Scene sc = sphtest::quiet_scene();
  sc.background_pressure = 0;
  sc.gradient_correction = false;
  RunSetup st = quiet_small(sc, 5, 9, 6);
  Solver s(std::move(st.system), st.model);
  double A[3][3] = {{1e4, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  set_linear_field(s, A, {});
  const auto& p = s.system().p;
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    worst = std::max(worst, std::abs(p.rates.drho[i] / (-p.cur.rho[i] * 1e4) - 1));
  std::printf("uncorrected SPH divergence of a linear field: worst relative error %.3g\n", worst);
  EXPECT_GT(worst, 1e-3);  // why gradient_correction is on by default
}

TEST(SphSolver, RigidMotionGivesNoStress) {
  Scene sc = sphtest::quiet_scene();
  sc.background_pressure = 0;
  sc.velocity = 0;
  sc.gamma_dis = 0;
  RunSetup st = quiet_small(sc);
  st.model.K_pt = 0;
  st.model.interface = false;
  Solver s(std::move(st.system), st.model);
  const double w = 2e5;  // 1/s rigid rotation about z and x, plus a translation
  double A[3][3] = {{0, -w, 0.3 * w}, {w, 0, 0}, {-0.3 * w, 0, 0}};
  set_linear_field(s, A, {5, -3, 1});
  const auto& p = s.system().p;
  const double mu = s.model().shear_modulus;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p.rates.dsxx[i], 0, 1e-9 * 2 * mu * w);
    EXPECT_NEAR(p.rates.dsxy[i], 0, 1e-9 * 2 * mu * w);
    EXPECT_NEAR(p.rates.dsxz[i], 0, 1e-9 * 2 * mu * w);
    EXPECT_NEAR(p.rates.drho[i], 0, 1e-9 * p.cur.rho[i] * w);
    EXPECT_NEAR(p.rates.ax[i], 0, 1e-9 * s.model().c_s * w);
  }
  // rigid translation over many steps: no stress, no density change, no acceleration
  double none[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  set_linear_field(s, none, {30, -20, 10});
  const double dt = s.stable_step().dt;
  for (int k = 0; k < 50; ++k) s.step(dt);
  double smax = 0, dr = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    smax = std::max({smax, std::abs(p.cur.sxx[i]), std::abs(p.cur.sxy[i]), std::abs(p.cur.szz[i])});
    dr = std::max(dr, std::abs(p.cur.rho[i] - s.system().material.rho0));
  }
  EXPECT_LT(smax, 1e-6);  // Pa
  EXPECT_LT(dr, 1e-12);
}

TEST(SphSolver, MomentumConservedToRoundOff) {
  Scene sc = sphtest::quiet_scene();
  sc.gamma_dis = 0;
  sc.velocity = 0;
  sc.kz_over_kx = 1.0;
  RunSetup st = quiet_small(sc);
  st.model.K_pt = 0;  // no external forces; SPH, viscosity and interface springs act
  Solver s(std::move(st.system), st.model);
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0, 1.0);
  auto& c = s.system().p.cur;
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.vx[i] = N(rng);
    c.vy[i] = N(rng);
    c.vz[i] = N(rng);
  }
  s.initialise();
  const Vec3 p0 = s.momentum();
  const double scale = body_mean_abs(s);
  const double dt = s.stable_step().dt;
  for (int k = 0; k < 100; ++k) s.step(dt);
  const Vec3 p1 = s.momentum();
  std::printf("momentum change / sum m|v|: %.2e %.2e %.2e\n", (p1.x - p0.x) / scale,
              (p1.y - p0.y) / scale, (p1.z - p0.z) / scale);
  EXPECT_LT(std::abs(p1.x - p0.x), 1e-13 * scale);
  EXPECT_LT(std::abs(p1.y - p0.y), 1e-13 * scale);
  EXPECT_LT(std::abs(p1.z - p0.z), 1e-13 * scale);
}

namespace {
// Worst |E(t) - E(0)| over a fixed time with cfl, relative to the initial kinetic energy.
double energy_drift(double cfl, double t_end, double* internal_share) {
  Scene sc = sphtest::quiet_scene();
  sc.cfl = cfl;
  sc.gamma_dis = 0;
  sc.velocity = 0;
  sc.alpha = sc.beta = 0;
  sc.energy_equation = "on";
  sc.background_pressure = 0;
  RunSetup st = quiet_small(sc);
  st.model.K_int = {st.model.K_int.x, st.model.K_int.x, st.model.K_int.x};
  Solver s(std::move(st.system), st.model);
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0, 0.05);
  auto& c = s.system().p.cur;
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.vx[i] = N(rng);
    c.vy[i] = N(rng);
    c.vz[i] = N(rng);
  }
  s.initialise();
  const Energies e0 = s.energies();
  const double dt = s.stable_step().dt;
  double worst = 0;
  while (s.time() < t_end) {
    s.step(dt);
    worst = std::max(worst, std::abs(s.energies().total() - e0.total()));
  }
  const Energies e1 = s.energies();
  *internal_share = std::abs(e1.internal) / e0.kinetic;
  std::printf("energy (cfl %.3g, dt %.3g s): E0 = %.6e J (kinetic %.3e), E1 = %.6e J (kinetic "
              "%.3e, internal %.3e, spring %.3e, interface %.3e); worst |dE|/KE0 = %.2e\n",
              cfl, dt, e0.total(), e0.kinetic, e1.total(), e1.kinetic, e1.internal, e1.spring,
              e1.interface, worst / e0.kinetic);
  return worst / e0.kinetic;
}
}  // namespace

TEST(SphSolver, EnergyConservedWithoutDissipation) {
  // No dissipation force, no viscosity, V = 0, isotropic interface springs (a potential):
  // kinetic + internal (energy equation on) + spring + interface energy is conserved up to
  // the time-integration error, which must shrink as dt^2 (second-order scheme).
  // Stated tolerance: 1e-2 of the initial kinetic energy at cfl 0.05 over 10 ns.
  double share = 0;
  const double e1 = energy_drift(0.1, 1e-8, &share);
  const double e2 = energy_drift(0.05, 1e-8, &share);
  EXPECT_LT(e2, 1e-2);
  EXPECT_LT(e2, 0.35 * e1);  // second order: a factor ~4 per halving of dt
  EXPECT_GT(share, 1e-2);    // energy really was exchanged with u
}

TEST(SphSolver, ViscosityRemovesEnergy) {
  // Viscosity turns kinetic energy into u; the total stays within 1e-2 (cfl 0.1).
  Scene sc = sphtest::quiet_scene();
  sc.gamma_dis = 0;
  sc.velocity = 0;
  sc.energy_equation = "on";
  sc.background_pressure = 0;
  sc.cfl = 0.1;
  RunSetup st = quiet_small(sc);
  st.model.K_pt = 0;
  st.model.interface = false;
  Solver s(std::move(st.system), st.model);
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0, 0.05);
  auto& c = s.system().p.cur;
  for (std::size_t i = 0; i < c.size(); ++i) c.vx[i] = N(rng);
  s.initialise();
  const double ke0 = s.energies().kinetic;
  const double dt = s.stable_step().dt;
  for (int k = 0; k < 200; ++k) s.step(dt);
  // total still conserved (viscous work goes to u), kinetic + elastic decays
  std::printf("viscosity: kinetic %.4e -> %.4e J, total %.6e -> %.6e J\n", ke0,
              s.energies().kinetic, ke0, s.energies().total());
  EXPECT_LT(s.energies().kinetic, ke0);
  EXPECT_NEAR(s.energies().total(), ke0, 1e-2 * ke0);
}

namespace {
RunSetup one_particle_setup(Scene sc) {
  sc.substrate_fixed_layers = 1;
  return make_setup(reference_params_small("A3000", 1, 1, 1), sc);
}
}  // namespace

TEST(SphSolver, SinglePTSpringOnRigidSubstrateSteadyState) {
  // One slider particle above one fixed substrate particle at the gap, V = 0: eq. (5) and
  // eq. (6) balance at z - z0 = K_z (h - gap) / (K + K_z).
  Scene sc = sphtest::quiet_scene();
  sc.velocity = 0;
  sc.gamma_dis = 7e6;  // close to critical damping 2 sqrt(K/m): settles in a few us
  RunSetup st = one_particle_setup(sc);
  const double h = st.h, Kz = st.model.K_int.z, K = st.model.K_pt;
  Solver s(std::move(st.system), st.model);
  s.initialise();
  const auto& p = s.system().p;
  const std::size_t i = p.body[0] == 0 ? 0 : 1;
  const double gap = p.cur.z[i] - p.cur.z[1 - i];
  const double dt = s.stable_step().dt;
  const long n = static_cast<long>(6e-6 / dt);
  for (long k = 0; k < n; ++k) s.step(dt);
  const double want = Kz * (h - gap) / (K + Kz);
  const double got = p.cur.z[i] - p.z0[i];
  std::printf("z offset: simulated %.6e m, analytic %.6e m\n", got, want);
  EXPECT_NEAR(got, want, 1e-4 * want);
  const ContactForces cf = s.contact_forces();
  EXPECT_NEAR(cf.normal, 0.0, 1e-4 * Kz * (h - gap));  // spring balances interface
}

TEST(SphSolver, SinglePTSpringDamperTransient) {
  // Slider particle started at rest, anchor moving at V, no interface: the lag
  // d = x0 + V t - x obeys d'' + gamma d' + omega^2 d = 0, d(0) = 0, d'(0) = V.
  Scene sc = sphtest::quiet_scene();
  sc.start = "rest";
  RunSetup st = one_particle_setup(sc);
  st.model.interface = false;
  const double V = st.model.V, g = st.model.gamma_dis;
  Solver s(std::move(st.system), st.model);
  s.initialise();
  const auto& p = s.system().p;
  const std::size_t i = p.body[0] == 0 ? 0 : 1;
  const double w2 = s.model().K_pt / p.m[i];
  const double disc = std::sqrt(g * g - 4 * w2);
  const double s1 = 0.5 * (-g + disc), s2 = 0.5 * (-g - disc);
  auto lag = [&](double t) { return V * (std::exp(s1 * t) - std::exp(s2 * t)) / (s1 - s2); };
  const double dt = s.stable_step().dt;
  double worst = 0;
  for (long k = 1; k <= static_cast<long>(2e-7 / dt); ++k) {
    s.step(dt);
    const double d = p.x0[i] + V * s.time() - p.cur.x[i];
    worst = std::max(worst, std::abs(d - lag(s.time())));
  }
  const double peak = lag(std::log(s2 / s1) / (s1 - s2));
  std::printf("PT spring/damper: peak lag %.4e m, worst deviation %.2e m\n", peak, worst);
  EXPECT_LT(worst, 1e-5 * peak);
}

TEST(SphSolver, OneAndTwoThreadsAgree) {
  Scene sc = sphtest::quiet_scene();
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    RunSetup st = quiet_small(sc, 6, 11, 4);
    st.model.parallel_min = 0;  // 628 particles: parallel even below the serial threshold
    Solver s(std::move(st.system), st.model);
    s.initialise();
    const double dt = s.stable_step().dt;
    std::vector<double> f;
    for (int k = 0; k < 60; ++k) {
      s.step(dt);
      const ContactForces cf = s.contact_forces();
      f.push_back(cf.friction);
      f.push_back(cf.normal);
    }
    return f;
  };
  const int saved = omp_get_max_threads();
  const auto a = run(1), b = run(2);
  omp_set_num_threads(saved);
  double scale = 0, worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    scale = std::max(scale, std::abs(a[k]));
    worst = std::max(worst, std::abs(a[k] - b[k]));
  }
  std::printf("1 vs 2 threads: worst force difference %.2e of max %.2e N\n", worst, scale);
  EXPECT_LE(worst, 1e-9 * scale);  // stated tolerance: 1e-9 relative (summation order only)
}
