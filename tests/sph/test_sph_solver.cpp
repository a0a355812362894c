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

TEST(SphSolver, UncorrectedGradientIsOffByTheKernelMoment) {
  // Without the correction the SPH divergence of v = (a x, 0, 0) at particle i is a M_xx(i),
  // M_xx = sum_j V_j (-dW/dr / r) x_ij^2 over its own body within the cut-off (the moment of
  // the kernel gradient; 1 for an untruncated kernel in the bulk). (a) Every particle of the
  // two-body system against that sum, written here; (b) a particle with a full neighbourhood in
  // a cube against the continuum moment of the kernel truncated at 2.5 h, 1.1133: the plain
  // gradient is 11 % off in the bulk and 40-90 % at the free surfaces (why the correction is on).
  Scene sc = sphtest::quiet_scene();
  sc.background_pressure = 0;
  sc.gradient_correction = false;
  RunSetup st = quiet_small(sc, 5, 9, 6);
  Solver s(std::move(st.system), st.model);
  const double a = 1e4;
  double A[3][3] = {{a, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  set_linear_field(s, A, {});
  const auto& p = s.system().p;
  const double h = s.model().kernel.h, rc2 = std::pow(s.model().kernel.radius(), 2);
  double worst = 0, worst_moment = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double Mxx = 0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i || p.body[j] != p.body[i]) continue;
      const double dx = p.cur.x[i] - p.cur.x[j], dy = p.cur.y[i] - p.cur.y[j], dz = p.cur.z[i] - p.cur.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < rc2) Mxx += p.m[j] / p.cur.rho[j] * sphtest::minus_F(r2, h) * dx * dx;
    }
    const double got = p.rates.drho[i] / (-p.cur.rho[i] * a);
    worst = std::max(worst, std::abs(got / Mxx - 1));
    worst_moment = std::max(worst_moment, std::abs(Mxx - 1));
  }
  std::printf("uncorrected divergence: worst |M_xx - 1| = %.3g over the bodies; solver vs the "
              "moment sum: %.2e\n", worst_moment, worst);
  EXPECT_LT(worst, 1e-6);  // the kernel table's interpolation (1e-7) and round-off
  EXPECT_GT(worst_moment, 0.3);
  // (b) the centre of a 15^3 cube (cut-off 2.5 h = 3 spacings: a full neighbourhood)
  const Material mat{3970.0, 163.4e9, 251e9};
  const double sp = 1e-6;
  System cube = sphtest::make_block(15, 15, 15, sp, mat);
  Model m;
  m.kernel = GaussianKernel(1.25 * sp, 2.5);  // 1.25: no lattice shell on the cut-off radius
  m.eos = EosParams{Eos::linear, mat.rho0, mat.bulk_modulus, 0.0, 4};
  m.shear_modulus = mat.shear_modulus;
  m.c_s = longitudinal_sound_speed(mat.bulk_modulus, mat.shear_modulus, mat.rho0);
  m.gradient_correction = false;
  m.interface = false;
  initialise_state(cube, m);
  for (std::size_t i = 0; i < cube.p.size(); ++i) cube.p.cur.vx[i] = a * cube.p.cur.x[i];
  Solver c(std::move(cube), m);
  c.initialise();
  const auto& q = c.system().p;
  std::size_t centre = 0;  // the particle at (7.5, 7, 7) sp (the solver may reorder them)
  for (std::size_t i = 0; i < q.size(); ++i)
    if (std::abs(q.cur.x[i] - 7.5 * sp) + std::abs(q.cur.y[i] - 7 * sp) + std::abs(q.cur.z[i] - 7 * sp) < 1e-3 * sp)
      centre = i;
  const double got = q.rates.drho[centre] / (-q.cur.rho[centre] * a);
  const double lattice = sphtest::lattice_moment(0, sp, 1.25 * sp, 2.5 * 1.25 * sp);
  const double want = sphtest::continuum_moment(0, 2.5);
  std::printf("  bulk: %.5f, lattice moment %.5f, continuum moment of the truncated kernel %.5f\n",
              got, lattice, want);
  EXPECT_NEAR(got / lattice, 1.0, 1e-6);
  EXPECT_NEAR(want, 1.1133, 1e-4);
  EXPECT_NEAR(lattice / want, 1.0, 0.02);  // the cut-off's jump on a lattice: measured 1.2 %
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

namespace {
// The power the Monaghan viscosity removes, written here from the paper's kernel (not the
// solver's table or physics.hpp): sum over same-body pairs within the cut-off of
// m_i m_j Pi_ij v_ij . g_ij, Pi_ij = (-alpha c mu + beta mu^2) / rho_mean for v_ij . r_ij < 0,
// mu = h v_ij . r_ij / (r^2 + eta2 h^2), g_ij = -minus_F r_ij.
double viscous_loss_rate(const Solver& s) {
  const auto& p = s.system().p;
  const State& c = p.cur;
  const Model& M = s.model();
  const double h = M.kernel.h, rc2 = std::pow(M.kernel.radius(), 2);
  double P = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.body[i] != p.body[j]) continue;
      const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j], dz = c.z[i] - c.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= rc2) continue;
      const double vr = (c.vx[i] - c.vx[j]) * dx + (c.vy[i] - c.vy[j]) * dy + (c.vz[i] - c.vz[j]) * dz;
      if (vr >= 0) continue;
      const double mu = h * vr / (r2 + M.eta2 * h * h);
      const double Pi = (-M.alpha * M.c_s * mu + M.beta * mu * mu) / (0.5 * (c.rho[i] + c.rho[j]));
      P += p.m[i] * p.m[j] * Pi * (-sphtest::minus_F(r2, h)) * vr;
    }
  return P;
}

struct ViscousRun {
  double stored_drop = 0;  // (kinetic + elastic) at the start minus at the end, J
  double predicted = 0;    // int of viscous_loss_rate dt (trapezoid over the steps), J
  double ledger = 0;       // the solver's own ledger, J
  double ke0 = 0;
};

// Closed body pair (no springs, no interface, no eq. 4), random velocities of spread v_rms
// along x, energy equation off: what leaves kinetic + elastic energy is the viscous loss.
ViscousRun viscous_run(double alpha, double beta, double v_rms, int steps) {
  Scene sc = sphtest::quiet_scene();
  sc.gamma_dis = 0;
  sc.velocity = 0;
  sc.energy_equation = "off";
  sc.background_pressure = 0;
  sc.cfl = 0.1;
  sc.alpha = alpha;
  sc.beta = beta;
  // the plain gradient: continuity, stress rate and momentum equation are then conjugate and
  // kinetic + elastic energy is kept without viscosity (with the correction the stress work
  // differs from the state's elastic energy by up to 40 % of KE here: test_sph_energy)
  sc.gradient_correction = false;
  RunSetup st = quiet_small(sc);
  st.model.K_pt = 0;
  st.model.interface = false;
  st.model.speed_guard = 0;
  Solver s(std::move(st.system), st.model);
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0, v_rms);
  auto& c = s.system().p.cur;
  for (std::size_t i = 0; i < c.size(); ++i) c.vx[i] = N(rng);
  s.initialise();
  auto stored = [&] {
    const StoredEnergy e = s.stored_energy();
    return e.kinetic + e.elastic;
  };
  ViscousRun r;
  r.ke0 = s.stored_energy().kinetic;
  const double e0 = stored();
  const double dt = s.stable_step().dt;
  double P = viscous_loss_rate(s);
  for (int k = 0; k < steps; ++k) {
    s.step(dt);
    const double P1 = viscous_loss_rate(s);
    r.predicted += 0.5 * dt * (P + P1);
    P = P1;
  }
  r.stored_drop = e0 - stored();
  r.ledger = s.ledger().viscous;
  std::printf("viscosity alpha %g beta %g, v_rms %g m/s, %d steps: KE0 %.4e J; kinetic+elastic "
              "drop %.5e J, predicted %.5e J, ledger %.5e J\n",
              alpha, beta, v_rms, steps, r.ke0, r.stored_drop, r.predicted, r.ledger);
  return r;
}
}  // namespace

TEST(SphSolver, ViscosityDissipatesThePredictedEnergy) {
  // Viscosity on (alpha 1, beta 2): kinetic + elastic energy falls by the integral of the
  // viscous power computed here, a large share of the initial kinetic energy. Viscosity off:
  // it stays (the scheme's own non-conservation). The difference is the viscous loss; a wrong
  // sign, a missing term, or alpha off by 10 % break the match (stated tolerance 3 %; measured:
  // drop vs prediction 0.2 %, ledger 0.03 %, without viscosity 0.2 % of the loss; beta alone at
  // 50 m/s 0.6 %).
  const ViscousRun on = viscous_run(1.0, 2.0, 0.05, 200);
  const ViscousRun off = viscous_run(0.0, 0.0, 0.05, 200);
  EXPECT_GT(on.predicted, 0.2 * on.ke0);
  EXPECT_NEAR(on.stored_drop, on.predicted, 0.03 * on.predicted);
  EXPECT_NEAR(on.ledger, on.predicted, 0.01 * on.predicted);
  EXPECT_LT(std::abs(off.stored_drop), 0.01 * on.predicted);
  EXPECT_EQ(off.predicted, 0.0);
  // the beta (quadratic) term alone, at speeds where it matters (50 m/s)
  const ViscousRun b = viscous_run(0.0, 2.0, 50.0, 200);
  const ViscousRun b0 = viscous_run(0.0, 0.0, 50.0, 200);
  EXPECT_GT(b.predicted, 0.02 * b.ke0);
  EXPECT_NEAR(b.stored_drop - b0.stored_drop, b.predicted, 0.05 * b.predicted);
}

TEST(SphSolver, EnergyEquationHoldsTheViscousHeat) {
  // With the energy equation on, the viscous loss goes into u: kinetic + elastic + the
  // heat in u is conserved; the heat alone is the loss (kinetic + internal is what
  // Energies::total() sums: u holds both the elastic work and the heat).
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
  const Energies e = s.energies();
  const double heat = e.internal - s.stored_energy().elastic;
  std::printf("energy equation: KE %.4e -> %.4e J, u %.4e J (elastic %.4e, heat %.4e), viscous "
              "ledger %.4e J\n", ke0, e.kinetic, e.internal, s.stored_energy().elastic, heat,
              s.ledger().viscous);
  EXPECT_NEAR(e.total(), ke0, 1e-2 * ke0);
  EXPECT_NEAR(heat, s.ledger().viscous, 0.05 * s.ledger().viscous);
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

namespace {
// The lag d = X(t) - (x - x0) of one slider particle on its PT spring (no interface, eq. 4's
// reference moving with the drive) obeys d'' + gamma d' + omega^2 d = X''(t), d(0) = 0,
// d'(0) = X'(0) - v(0); integrated here with RK4 at a step far below the solver's.
double lag_reference(double t_end, double g, double w2, double d1, double (*X2)(double, double, double),
                     double V, double Tr) {
  double d = 0, u = d1, t = 0;
  const long n = 20000;
  const double hs = t_end / n;
  auto f = [&](double tt, double dd, double uu, double& dd_dt, double& du_dt) {
    dd_dt = uu;
    du_dt = X2(tt, V, Tr) - g * uu - w2 * dd;
  };
  for (long k = 0; k < n; ++k) {
    double a1, b1, a2, b2, a3, b3, a4, b4;
    f(t, d, u, a1, b1);
    f(t + hs / 2, d + hs / 2 * a1, u + hs / 2 * b1, a2, b2);
    f(t + hs / 2, d + hs / 2 * a2, u + hs / 2 * b2, a3, b3);
    f(t + hs, d + hs * a3, u + hs * b3, a4, b4);
    d += hs / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    u += hs / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
    t += hs;
  }
  return d;
}
double no_accel(double, double, double) { return 0.0; }
double ramp_accel(double t, double V, double Tr) { return t < Tr ? V / Tr : 0.0; }
}  // namespace

TEST(SphSolver, StartModesFollowTheirDrive) {
  // moving: the particle starts at V with the anchor, the lag stays 0 (x = x0 + V t);
  // rest: it starts at rest, d'(0) = V; ramp: at rest, the drive X = V t^2 / (2 T) up to T,
  // then V (t - T/2), forcing X'' = V / T for t < T. Each against the ODE above.
  const double Tr = 1e-7, t_end = 3e-7;
  for (const char* mode : {"moving", "rest", "ramp"}) {
    Scene sc = sphtest::quiet_scene();
    sc.start = mode;
    sc.ramp_time = Tr;
    RunSetup st = one_particle_setup(sc);
    st.model.interface = false;
    const double V = st.model.V, g = st.model.gamma_dis;
    Solver s(std::move(st.system), st.model);
    s.initialise();
    const auto& p = s.system().p;
    const std::size_t i = p.body[0] == 0 ? 0 : 1;
    const std::string m = mode;
    EXPECT_DOUBLE_EQ(p.cur.vx[i], m == "moving" ? V : 0.0) << m;
    EXPECT_DOUBLE_EQ(s.stored_energy().kinetic, m == "moving" ? 0.5 * p.m[i] * V * V : 0.0) << m;
    if (m == "ramp") {
      EXPECT_DOUBLE_EQ(s.model().drive_distance(Tr), 0.5 * V * Tr) << m;
      EXPECT_DOUBLE_EQ(s.model().drive_distance(2 * Tr), 1.5 * V * Tr) << m;
      EXPECT_DOUBLE_EQ(s.model().drive_velocity(0.5 * Tr), 0.5 * V) << m;
    }
    const double w2 = s.model().K_pt / p.m[i];
    const double dt = s.stable_step().dt;
    double worst = 0, peak = 0;
    const long n = static_cast<long>(t_end / dt);
    for (long k = 1; k <= n; ++k) {
      s.step(dt);
      if (k % 25 != 0 && k != n) continue;
      const double d = s.model().drive_distance(s.time()) - (p.cur.x[i] - p.x0[i]);
      const double want = m == "ramp" ? lag_reference(s.time(), g, w2, 0.0, ramp_accel, V, Tr)
                          : m == "rest" ? lag_reference(s.time(), g, w2, V, no_accel, V, Tr)
                                        : 0.0;
      worst = std::max(worst, std::abs(d - want));
      peak = std::max(peak, std::abs(want));
    }
    std::printf("start %s: peak lag %.4e m, worst deviation from the ODE %.2e m\n", mode, peak, worst);
    if (m == "moving") {
      EXPECT_LT(worst, 1e-9 * V * t_end);
    } else {
      EXPECT_GT(peak, 0) << m;
      EXPECT_LT(worst, 1e-4 * peak) << m;
    }
  }
  // the two-body system: the slider starts at V (moving) or at rest; the substrate at rest
  for (const char* mode : {"moving", "rest", "ramp"}) {
    Scene sc = sphtest::quiet_scene();
    sc.start = mode;
    RunSetup st = quiet_small(sc);
    Solver s(std::move(st.system), st.model);
    s.initialise();
    const auto& p = s.system().p;
    double ke = 0, m_slider = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      ke += 0.5 * p.m[i] * (p.cur.vx[i] * p.cur.vx[i] + p.cur.vy[i] * p.cur.vy[i] + p.cur.vz[i] * p.cur.vz[i]);
      if (p.body[i] == 0) m_slider += p.m[i];
    }
    const double V = s.model().V;
    EXPECT_NEAR(ke, std::string(mode) == "moving" ? 0.5 * m_slider * V * V : 0.0, 1e-12 * m_slider * V * V) << mode;
  }
}

TEST(SphSolver, MomentumCorrectionConservesMomentum) {
  // With L in the momentum equation the pair force is (B_i + B_j) . g_ij with B = sigma L /
  // rho^2 no longer symmetric: still antisymmetric in (i, j), so the total momentum is kept to
  // round-off; and the bodies' response differs from the default (the correction acts).
  auto run = [](bool corr, Vec3* dp, double* scale) {
    Scene sc = sphtest::quiet_scene();
    sc.gamma_dis = 0;
    sc.velocity = 0;
    sc.kz_over_kx = 1.0;
    sc.momentum_correction = corr;
    RunSetup st = quiet_small(sc);
    st.model.K_pt = 0;
    st.model.speed_guard = 0;  // the corrected momentum equation grows a surface mode: 20 steps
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
    *scale = body_mean_abs(s);
    const double dt = s.stable_step().dt;
    for (int k = 0; k < 20; ++k) s.step(dt);
    const Vec3 p1 = s.momentum();
    *dp = {p1.x - p0.x, p1.y - p0.y, p1.z - p0.z};
    return s.stored_energy().kinetic;
  };
  Vec3 dp, dp0;
  double scale = 0, scale0 = 0;
  const double ke = run(true, &dp, &scale), ke0 = run(false, &dp0, &scale0);
  std::printf("momentum correction: momentum change / sum m|v| %.2e %.2e %.2e; kinetic energy "
              "after 20 steps %.6e J (default %.6e J)\n",
              dp.x / scale, dp.y / scale, dp.z / scale, ke, ke0);
  EXPECT_LT(std::abs(dp.x), 1e-13 * scale);
  EXPECT_LT(std::abs(dp.y), 1e-13 * scale);
  EXPECT_LT(std::abs(dp.z), 1e-13 * scale);
  EXPECT_GT(std::abs(ke / ke0 - 1), 1e-3);
}
