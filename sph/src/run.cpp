#include "oxfric/sph/run.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "oxfric/common/atomic_file.hpp"
#include "oxfric/common/errors.hpp"
#include "oxfric/common/format.hpp"
#include "oxfric/common/log.hpp"
#include "oxfric/common/run_info.hpp"

namespace fs = std::filesystem;

namespace oxfric::sph {

// ---------------------------------------------------------------- statistics
void BlockAverager::add(double d, double value) {
  if (!std::isfinite(value)) return;
  long b = static_cast<long>(std::floor(d / length_ * (1 - 1e-12)));
  if (b < 0) b = 0;
  if (static_cast<std::size_t>(b) >= sum_.size()) {
    sum_.resize(static_cast<std::size_t>(b) + 1, 0.0);
    n_.resize(static_cast<std::size_t>(b) + 1, 0);
  }
  sum_[static_cast<std::size_t>(b)] += value;
  ++n_[static_cast<std::size_t>(b)];
  current_ = std::max(current_, b);
  sum2_ += value * value;
  if (std::abs(value) > std::abs(peak_)) peak_ = value;
  ++count_;
}

long BlockAverager::completed_blocks() const {
  if (current_ < 0) return 0;
  return closed_ ? current_ + 1 : current_;
}

std::vector<double> BlockAverager::block_means() const {
  std::vector<double> m;
  for (long b = 0; b < completed_blocks(); ++b)
    if (n_[static_cast<std::size_t>(b)] > 0)
      m.push_back(sum_[static_cast<std::size_t>(b)] / static_cast<double>(n_[static_cast<std::size_t>(b)]));
  return m;
}

SeriesStats BlockAverager::stats() const {
  SeriesStats s;
  const auto m = block_means();
  s.blocks = static_cast<long>(m.size());
  s.samples = count_;
  s.rms = count_ ? std::sqrt(sum2_ / static_cast<double>(count_)) : 0.0;
  s.peak = peak_;
  if (m.empty()) {
    s.mean = s.error = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double mean = 0;
  for (double v : m) mean += v;
  mean /= static_cast<double>(m.size());
  double var = 0;
  for (double v : m) var += (v - mean) * (v - mean);
  s.mean = mean;
  s.error = m.size() > 1 ? std::sqrt(var / static_cast<double>(m.size() * (m.size() - 1)))
                         : std::numeric_limits<double>::quiet_NaN();
  return s;
}

// ---------------------------------------------------------------- setup
namespace {

double norm3(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// Shortest lattice vector i l_a + j l_b along the sliding axis: the period of the contact.
double lattice_period(const coarsegrain::Params& p, int axis) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j) {
      if (i == 0 && j == 0) continue;
      const double vx = i * p.l_a[0] + j * p.l_b[0], vy = i * p.l_a[1] + j * p.l_b[1];
      const double len = std::hypot(vx, vy);
      const double off = axis == 0 ? std::abs(vy) : std::abs(vx);
      if (off < 1e-9 * len && len < best) best = len;
    }
  if (!std::isfinite(best)) best = axis == 0 ? norm3(p.l_a) : norm3(p.l_b);
  return best;
}

}  // namespace

RunSetup make_setup(const coarsegrain::Params& P, const Scene& sc, const std::string& params_file) {
  validate_scene(sc, sc.file);
  RunSetup st;
  auto need = [&](double v, const char* key) {
    if (!(v > 0) || !std::isfinite(v))
      throw InputError(params_file, key, "must be a positive number for the SPH run (got " +
                                             format_number(v) + ")");
  };
  need(P.density.value, "material.density");
  need(P.shear_modulus.value, "material.shear_modulus");
  need(P.M_CG.value, "M_CG");
  need(P.K_x.value, "K_x");
  need(P.K_y.value, "K_y");
  need(P.initial_gap, "initial_gap");
  const double K_bulk = sc.bulk_modulus > 0 ? sc.bulk_modulus : P.bulk_modulus.value;
  if (!(K_bulk > 0))
    throw InputError(params_file, "material.bulk_modulus",
                     "no bulk modulus (neither the scene's bulk_modulus nor params.yaml gives one)");
  if (P.slider.N_x < 1 || P.slider.N_y < 1 || P.slider.N_z < 1 || P.substrate.N_x < 1 ||
      P.substrate.N_y < 1 || P.substrate.N_z < 1)
    throw InputError(params_file, "slider/substrate", "lattice counts N_x, N_y, N_z must be >= 1");

  const double sa = P.spacing_a > 0 ? P.spacing_a : norm3(P.l_a);
  const double sb = P.spacing_b > 0 ? P.spacing_b : norm3(P.l_b);
  const double scc = P.spacing_c > 0 ? P.spacing_c : norm3(P.l_c);
  st.h = sc.h_factor * std::max({sa, sb, scc});
  if (!(st.h > P.initial_gap))
    throw InputError(sc.file, "h_factor",
                     strprintf("h = h_factor * max(|l_a|, |l_b|, |l_c|) = %.6g * %.6g m = %.6g m "
                               "does not exceed the initial gap |l_c| = %.6g m: the interface "
                               "springs act only for r < h, so the contact would be empty and the "
                               "interface would never act (raise h_factor above %.4g)",
                               sc.h_factor, std::max({sa, sb, scc}), st.h, P.initial_gap,
                               P.initial_gap / std::max({sa, sb, scc})));

  Model& m = st.model;
  m.kernel = GaussianKernel(st.h, sc.cutoff);
  m.eos.form = sc.eos == "murnaghan" ? Eos::murnaghan : Eos::linear;
  m.eos.rho0 = P.density.value;
  m.eos.bulk_modulus = K_bulk;
  m.eos.background_pressure = sc.background_pressure;
  m.eos.murnaghan_n = sc.murnaghan_n;
  m.shear_modulus = P.shear_modulus.value;
  m.c_s = longitudinal_sound_speed(K_bulk, m.shear_modulus, m.eos.rho0);
  m.alpha = sc.alpha;
  m.beta = sc.beta;
  m.eta2 = sc.eta2;
  m.gradient_correction = sc.gradient_correction;
  m.momentum_correction = sc.momentum_correction;
  m.correction_interval = sc.correction_interval;
  m.full_list = sc.neighbour_list == "full";
  m.energy_equation = sc.energy_equation == "on";  // neither EOS uses u: 'auto' means off
  m.gamma_dis = sc.gamma_dis;
  m.K_pt = P.K.value;
  m.axis = sc.sliding_direction == "y" ? 1 : 0;
  m.V = sc.velocity;
  m.start = sc.start == "rest" ? StartMode::rest : sc.start == "ramp" ? StartMode::ramp
                                                                        : StartMode::moving;
  m.ramp_time = sc.ramp_time;
  m.skin = sc.skin;
  m.contact_skin = sc.contact_skin;
  m.cfl = sc.cfl;
  m.spring_safety = sc.spring_safety;
  m.damping_safety = sc.damping_safety;
  m.speed_guard = sc.speed_guard;
  st.K_z = sc.kz_over_kx * P.K_x.value;
  st.K_z_source = "kz_over_kx * K_x";
  for (const auto& e : P.K_z)
    if (std::abs(e.kz_over_kx - sc.kz_over_kx) <= 1e-9 * std::max(1.0, sc.kz_over_kx)) {
      st.K_z = e.K_z;
      st.K_z_source = "params.yaml K_z entry";
    }
  m.K_int = {P.K_x.value, P.K_y.value, st.K_z};
  m.interface = true;

  LatticeSpec L{};
  for (int d = 0; d < 3; ++d) {
    L.l_a[d] = P.l_a[static_cast<std::size_t>(d)];
    L.l_b[d] = P.l_b[static_cast<std::size_t>(d)];
    L.l_c[d] = P.l_c[static_cast<std::size_t>(d)];
  }
  L.slider_N[0] = P.slider.N_x;
  L.slider_N[1] = P.slider.N_y;
  L.slider_N[2] = P.slider.N_z;
  L.substrate_N[0] = P.substrate.N_x;
  L.substrate_N[1] = P.substrate.N_y;
  L.substrate_N[2] = P.substrate.N_z;
  L.gap = P.initial_gap;
  L.mass = P.M_CG.value;
  Material mat{P.density.value, P.shear_modulus.value, K_bulk};
  st.system = build_two_body_system(L, mat, sc.slider_fixed_layers, sc.substrate_fixed_layers);
  initialise_state(st.system, m);
  st.period = lattice_period(P, m.axis);
  return st;
}

// ---------------------------------------------------------------- run
namespace {

double time_for_distance(const Model& m, double d) {
  if (m.V <= 0) return 0;
  if (m.start == StartMode::ramp && m.ramp_time > 0) {
    const double dr = 0.5 * m.V * m.ramp_time;
    if (d <= dr) return std::sqrt(2 * d * m.ramp_time / m.V);
    return m.ramp_time + (d - dr) / m.V;
  }
  return d / m.V;
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  long t = static_cast<long>(s + 0.5);
  if (t >= 3600) return strprintf("%ldh%02ldm", t / 3600, (t % 3600) / 60);
  if (t >= 60) return strprintf("%ldm%02lds", t / 60, t % 60);
  return strprintf("%lds", t);
}

void emit_stats(YAML::Emitter& o, const char* key, const SeriesStats& s, const char* unit,
                const double* ratio = nullptr, const double* ratio_err = nullptr) {
  o << YAML::Key << key << YAML::Value << YAML::BeginMap;
  o << YAML::Key << "value" << YAML::Value << s.mean;
  o << YAML::Key << "error" << YAML::Value << s.error;
  o << YAML::Key << "rms" << YAML::Value << s.rms;
  o << YAML::Key << "peak" << YAML::Value << s.peak;
  o << YAML::Key << "unit" << YAML::Value << unit;
  if (ratio) {
    o << YAML::Key << "ratio_of_means" << YAML::Value << *ratio;
    o << YAML::Key << "ratio_of_means_error" << YAML::Value << *ratio_err;
  }
  o << YAML::Key << "blocks" << YAML::Value << s.blocks;
  o << YAML::Key << "samples" << YAML::Value << s.samples;
  o << YAML::EndMap;
}

}  // namespace

RunResult run_friction(const coarsegrain::Params& P, const Scene& sc, const std::string& out_dir,
                       RunInfo* info, const std::string& params_file) {
  Stopwatch wall;
  RunSetup st = make_setup(P, sc, params_file);
  const Model model = st.model;
  const std::size_t n = st.system.p.size();
  const int axis = model.axis;
  log_info(strprintf("sph: %s, %zu particles (slider %zu, substrate %zu), %d threads",
                     P.system.c_str(), n, st.system.bodies[0].size(), st.system.bodies[1].size(),
                     omp_get_max_threads()));
  log_info(strprintf("  h = %.6g m (h_factor %.4g), cut-off %.3g h, c_s = %.6g m/s, K = %.4g Pa "
                     "(%s), G = %.4g Pa, p_bg = %.4g Pa",
                     st.h, sc.h_factor, sc.cutoff, model.c_s, model.eos.bulk_modulus,
                     sc.bulk_modulus > 0 ? "scene" : "params.yaml", model.shear_modulus,
                     model.eos.background_pressure));
  log_info(strprintf("  K = %.6g N/m, K_x = %.6g, K_y = %.6g, K_z = %.6g N/m (%s, Kz/Kx = %.4g), "
                     "sliding %s at %.4g m/s, lattice period %.6g m",
                     model.K_pt, model.K_int.x, model.K_int.y, model.K_int.z,
                     st.K_z_source.c_str(), sc.kz_over_kx, sc.sliding_direction.c_str(),
                     model.V, st.period));

  Solver solver(std::move(st.system), model);
  solver.initialise();
  RunResult res;
  res.stable = solver.stable_step();
  long n_sub = static_cast<long>(std::ceil(sc.time_step / res.stable.dt * (1 - 1e-12)));
  if (n_sub < 1) n_sub = 1;
  log_info(strprintf("  stable step %.4g s (CFL %.4g s, spring %.4g s [omega_max %.4g 1/s], "
                     "damping %.4g s): limited by %s",
                     res.stable.dt, res.stable.cfl, res.stable.spring, res.stable.omega_max,
                     res.stable.damping, res.stable.limit.c_str()));
  if (n_sub > 1 && sc.time_step_policy == "refuse")
    throw InputError(sc.file, "time_step",
                     strprintf("the requested step %.4g s exceeds the stable step %.4g s set by "
                               "the %s limit; use a step <= %.4g s or time_step_policy: substep",
                               sc.time_step, res.stable.dt, res.stable.limit.c_str(),
                               res.stable.dt));
  double dt = sc.time_step / static_cast<double>(n_sub);
  log_info(strprintf("  time step %.4g s = output interval %.4g s / %ld sub-steps", dt,
                     sc.time_step, n_sub));

  const double block_len = st.period * static_cast<double>(sc.block_periods);
  const long n_blocks = std::max(1L, static_cast<long>(std::ceil(sc.slide_distance / block_len * (1 - 1e-9))));
  const double window = block_len * static_cast<double>(n_blocks);
  const double total = sc.settle_distance + window;
  const double t_end = time_for_distance(model, total);
  const long n_out = model.V > 0 ? static_cast<long>(std::ceil(t_end / sc.time_step * (1 - 1e-12)))
                                 : static_cast<long>(std::ceil(window / sc.time_step));
  log_info(strprintf("  settle %.4g m, then %ld blocks of %ld period(s) = %.4g m: %ld outputs",
                     sc.settle_distance, n_blocks, sc.block_periods, window, n_out));

  fs::create_directories(out_dir);
  AtomicFile series(fs::path(out_dir) / "series.csv");
  auto& os = series.stream();
  const char* ax = axis == 0 ? "x" : "y";
  os << "# oxfric sph series: " << P.system << ", sliding " << ax << " at " << model.V
     << " m/s, Kz/Kx = " << sc.kz_over_kx << "; forces summed over the slider's contact layer "
     << "(eqs. 7, 8); t = tangential (sliding axis)\n";
  os << "time[s],distance[m],friction_force[N],normal_force[N],friction_coefficient[1],"
        "spring_force_t[N],spring_force_z[N],interface_force_t[N],interface_force_z[N],"
        "slider_lag[m],contact_pairs[1],kinetic_energy_rel[J]";
  if (model.energy_equation) os << ",internal_energy[J]";
  os << "\n";

  BlockAverager bf(block_len), bn(block_len), bc(block_len);
  const Body slider = solver.system().bodies[0];
  const bool tty = isatty(2) != 0;
  const bool progress = sc.progress && log_level() >= LogLevel::info;
  Stopwatch clock, last_print;
  long n_sub_now = n_sub;
  long out = 0;
  try {
    for (out = 1; out <= n_out; ++out) {
      for (long k = 0; k < n_sub_now; ++k) solver.step(dt);
      // the stable step can shrink (velocities): sub-step more, or refuse
      if (out % 10 == 0) {
        const StableStep s2 = solver.stable_step();
        if (dt > s2.dt * 1.02) {  // 2 % hysteresis: the CFL bound moves with v_rel
          if (sc.time_step_policy == "refuse")
            throw RunError(strprintf("at t = %.6g s the stable step fell to %.4g s (%s), below "
                                     "the step %.4g s (time_step_policy: refuse)",
                                     solver.time(), s2.dt, s2.limit.c_str(), dt));
          n_sub_now = static_cast<long>(std::ceil(sc.time_step / s2.dt));
          dt = sc.time_step / static_cast<double>(n_sub_now);
          log_warn(strprintf("stable step fell to %.4g s (%s): now %ld sub-steps", s2.dt,
                             s2.limit.c_str(), n_sub_now));
          ++res.clamps;
        }
      }
      solver.remember_good_state();
      const double t = solver.time();
      const double d = model.drive_distance(t);
      const ContactForces cf = solver.contact_forces();
      const double cof = cf.normal != 0 ? cf.friction / cf.normal
                                        : std::numeric_limits<double>::quiet_NaN();
      // slider lag and kinetic energy relative to the drive
      const auto& ps = solver.system().p;
      double lag = 0, ke = 0;
      const double Vd = model.drive_velocity(t), X = model.drive_distance(t);
      for (std::size_t i = 0; i < ps.n_owned; ++i) {
        const bool driven = solver.system().bodies[ps.body[i]].driven;
        double vx = ps.cur.vx[i], vy = ps.cur.vy[i];
        if (driven) {
          (axis == 0 ? vx : vy) -= Vd;
          lag += axis == 0 ? ps.x0[i] + X - ps.cur.x[i] : ps.y0[i] + X - ps.cur.y[i];
        }
        ke += 0.5 * ps.m[i] * (vx * vx + vy * vy + ps.cur.vz[i] * ps.cur.vz[i]);
      }
      lag /= static_cast<double>(slider.size());
      const double ft = axis == 0 ? cf.spring.x : cf.spring.y;
      const double it = axis == 0 ? cf.interface.x : cf.interface.y;
      os << format_number(t, 12) << ',' << format_number(d, 12) << ','
         << format_number(cf.friction, 10) << ',' << format_number(cf.normal, 10) << ','
         << format_number(cof, 10) << ',' << format_number(ft, 10) << ','
         << format_number(cf.spring.z, 10) << ',' << format_number(it, 10) << ','
         << format_number(cf.interface.z, 10) << ',' << format_number(lag, 10) << ','
         << cf.pairs << ',' << format_number(ke, 10);
      if (model.energy_equation) os << ',' << format_number(solver.energies().internal, 10);
      os << '\n';
      if (d > sc.settle_distance) {
        const double dw = d - sc.settle_distance;
        if (dw <= window * (1 + 1e-9)) {
          bf.add(dw, cf.friction);
          bn.add(dw, cf.normal);
          bc.add(dw, cof);
        }
      }
      // target error
      if (sc.target_error > 0 && bc.completed_blocks() >= sc.min_blocks) {
        const SeriesStats s = bc.stats();
        if (std::isfinite(s.error) && s.error <= sc.target_error * std::abs(s.mean)) {
          res.stopped_on_target = true;
          log_info(strprintf("target error reached: COF = %.6g +- %.3g after %ld blocks", s.mean,
                             s.error, s.blocks));
          ++out;
          break;
        }
      }
      if (progress && (last_print.seconds() > (tty ? 1.0 : 10.0) || out == n_out)) {
        last_print.reset();
        const SeriesStats s = bc.stats();
        const double el = clock.seconds();
        const double sps = static_cast<double>(solver.counters().steps) / std::max(el, 1e-9);
        const double eta = el / static_cast<double>(out) * static_cast<double>(n_out - out);
        std::string cofs = s.blocks > 0 ? strprintf("COF %.5g +- %.2g (%ld blk)", s.mean, s.error, s.blocks)
                                        : (d > sc.settle_distance ? "COF (first block)" : "settling");
        std::fprintf(stderr, "%sstep %ld  d = %.4g um  %s  %.1f steps/s  ETA %s%s",
                     tty ? "\r\033[K" : "", solver.counters().steps, d * 1e6, cofs.c_str(), sps,
                     hms(eta).c_str(), tty ? "" : "\n");
        std::fflush(stderr);
      }
    }
  } catch (const RunError&) {
    if (progress && tty) std::fprintf(stderr, "\n");
    series.commit();
    const std::string snap = (fs::path(out_dir) / "last_good_state.csv").string();
    solver.write_state_csv(snap, solver.last_good(), solver.last_good_time());
    log_warn("run stopped; series so far in " + (fs::path(out_dir) / "series.csv").string() +
             ", last good state (t = " + format_number(solver.last_good_time()) + " s) in " + snap);
    throw;
  }
  if (progress && tty) std::fprintf(stderr, "\n");
  series.commit();
  if (!res.stopped_on_target) {
    bf.close();
    bn.close();
    bc.close();
  }
  res.outputs = out - 1;
  res.friction = bf.stats();
  res.normal = bn.stats();
  res.cof = bc.stats();
  {  // ratio of means and its error from the block means of F_fri and F_nor
    const auto mf = bf.block_means(), mn = bn.block_means();
    double sf = 0, sn = 0;
    for (std::size_t b = 0; b < mf.size(); ++b) {
      sf += mf[b];
      sn += mn[b];
    }
    res.cof_ratio_of_means = sn != 0 ? sf / sn : std::numeric_limits<double>::quiet_NaN();
    // jackknife over blocks
    const std::size_t nb = mf.size();
    if (nb > 1) {
      double jm = 0;
      std::vector<double> jk(nb);
      for (std::size_t b = 0; b < nb; ++b) {
        jk[b] = (sf - mf[b]) / (sn - mn[b]);
        jm += jk[b];
      }
      jm /= static_cast<double>(nb);
      double v = 0;
      for (double x : jk) v += (x - jm) * (x - jm);
      res.cof_ratio_of_means_error = std::sqrt(v * static_cast<double>(nb - 1) / static_cast<double>(nb));
    } else {
      res.cof_ratio_of_means_error = std::numeric_limits<double>::quiet_NaN();
    }
  }
  const Counters& cn = solver.counters();
  res.steps = cn.steps;
  res.sub_steps = n_sub_now;
  res.dt = dt;
  res.wall_s = wall.seconds();
  const double loop_s = clock.seconds();
  res.pairs_per_s = cn.directed_pairs_total / std::max(loop_s, 1e-9);
  res.steps_per_s = static_cast<double>(cn.steps) / std::max(loop_s, 1e-9);
  res.neighbours_per_particle = cn.directed_pairs_last / static_cast<double>(n);
  res.memory_bytes = static_cast<double>(solver.memory_bytes());
  res.clamps += cn.clamps;
  res.status = res.stopped_on_target ? "target_error_reached" : "completed";
  if (sc.write_final_state)
    solver.write_state_csv((fs::path(out_dir) / "final_state.csv").string(), solver.system().p.cur,
                           solver.time());

  // summary.yaml
  YAML::Emitter o;
  o << YAML::BeginMap;
  o << YAML::Key << "schema" << YAML::Value << "oxfric/sph-summary";
  o << YAML::Key << "version" << YAML::Value << 1;
  o << YAML::Key << "system" << YAML::Value << P.system;
  o << YAML::Key << "status" << YAML::Value << res.status;
  emit_stats(o, "friction_force", res.friction, "N");
  emit_stats(o, "normal_force", res.normal, "N");
  emit_stats(o, "friction_coefficient", res.cof, "1", &res.cof_ratio_of_means,
             &res.cof_ratio_of_means_error);
  o << YAML::Key << "kz_over_kx" << YAML::Value << sc.kz_over_kx;
  o << YAML::Key << "sliding_direction" << YAML::Value << sc.sliding_direction;
  o << YAML::Key << "steps" << YAML::Value << res.outputs;
  o << YAML::Key << "sub_steps" << YAML::Value << res.sub_steps;
  o << YAML::Key << "integration_steps" << YAML::Value << res.steps;
  emit_quantity(o, "wall_time", res.wall_s, "s");
  emit_quantity(o, "time_step", res.dt, "s");
  emit_quantity(o, "output_interval", sc.time_step, "s");
  o << YAML::Key << "stable_time_step" << YAML::Value << YAML::BeginMap;
  o << YAML::Key << "value" << YAML::Value << res.stable.dt;
  o << YAML::Key << "unit" << YAML::Value << "s";
  o << YAML::Key << "cfl" << YAML::Value << res.stable.cfl;
  o << YAML::Key << "spring" << YAML::Value << res.stable.spring;
  o << YAML::Key << "damping" << YAML::Value << res.stable.damping;
  o << YAML::Key << "omega_max" << YAML::Value << res.stable.omega_max;
  o << YAML::Key << "limited_by" << YAML::Value << res.stable.limit;
  o << YAML::EndMap;
  o << YAML::Key << "measurement" << YAML::Value << YAML::BeginMap;
  emit_quantity(o, "settle_distance", sc.settle_distance, "m");
  emit_quantity(o, "window", window, "m");
  emit_quantity(o, "lattice_period", st.period, "m");
  o << YAML::Key << "block_periods" << YAML::Value << sc.block_periods;
  o << YAML::Key << "blocks_planned" << YAML::Value << n_blocks;
  emit_quantity(o, "sliding_distance", model.drive_distance(solver.time()), "m");
  o << YAML::EndMap;
  o << YAML::Key << "derived" << YAML::Value << YAML::BeginMap;
  emit_quantity(o, "h", st.h, "m");
  emit_quantity(o, "cutoff_radius", model.kernel.radius(), "m");
  emit_quantity(o, "kernel_truncation_error", kernel_truncated_integral(sc.cutoff) - 1.0, "1");
  emit_quantity(o, "sound_speed", model.c_s, "m/s");
  emit_quantity(o, "bulk_modulus", model.eos.bulk_modulus, "Pa");
  emit_quantity(o, "shear_modulus", model.shear_modulus, "Pa");
  emit_quantity(o, "K", model.K_pt, "N/m");
  emit_quantity(o, "K_x", model.K_int.x, "N/m");
  emit_quantity(o, "K_y", model.K_int.y, "N/m");
  emit_quantity(o, "K_z", model.K_int.z, "N/m");
  o << YAML::Key << "K_z_source" << YAML::Value << st.K_z_source;
  o << YAML::Key << "energy_equation" << YAML::Value << model.energy_equation;
  o << YAML::Key << "particles" << YAML::Value << n;
  o << YAML::EndMap;
  o << YAML::Key << "performance" << YAML::Value << YAML::BeginMap;
  o << YAML::Key << "threads" << YAML::Value << omp_get_max_threads();
  o << YAML::Key << "pairs_per_second" << YAML::Value << res.pairs_per_s;
  o << YAML::Key << "steps_per_second" << YAML::Value << res.steps_per_s;
  o << YAML::Key << "neighbours_per_particle" << YAML::Value << res.neighbours_per_particle;
  o << YAML::Key << "memory_bytes_per_particle" << YAML::Value << res.memory_bytes / static_cast<double>(n);
  o << YAML::Key << "inner_list_rebuilds" << YAML::Value << cn.inner_rebuilds;
  o << YAML::Key << "contact_list_rebuilds" << YAML::Value << cn.contact_rebuilds;
  o << YAML::Key << "clamps" << YAML::Value << res.clamps;
  o << YAML::Key << "singular_corrections_last_step" << YAML::Value << cn.singular_corrections;
  o << YAML::EndMap;
  o << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  emit_scene(o, sc);
  o << YAML::EndMap;
  if (info) {
    info->extra.emplace_back("threads", std::to_string(omp_get_max_threads()));
    info->emit(o);
  }
  o << YAML::EndMap;
  write_file_atomic(fs::path(out_dir) / "summary.yaml", std::string(o.c_str()) + "\n");

  log_info(strprintf("sph done: %ld outputs x %ld sub-steps = %ld steps in %.1f s "
                     "(%.3g steps/s, %.3g pairs/s, %.0f neighbours/particle, %.0f B/particle, "
                     "%ld clamps)",
                     res.outputs, res.sub_steps, res.steps, res.wall_s, res.steps_per_s,
                     res.pairs_per_s, res.neighbours_per_particle,
                     res.memory_bytes / static_cast<double>(n), res.clamps));
  log_info(strprintf("  friction force %.5g +- %.2g N (rms %.3g, peak %.3g); normal force %.5g +- "
                     "%.2g N; COF %.5g +- %.2g (mean of ratios), %.5g +- %.2g (ratio of means)",
                     res.friction.mean, res.friction.error, res.friction.rms, res.friction.peak,
                     res.normal.mean, res.normal.error, res.cof.mean, res.cof.error,
                     res.cof_ratio_of_means, res.cof_ratio_of_means_error));
  return res;
}

}  // namespace oxfric::sph
