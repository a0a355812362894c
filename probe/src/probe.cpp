#include "oxfric/probe/probe.hpp"

#include <cmath>
#include <filesystem>

#include "oxfric/common/errors.hpp"
#include "oxfric/common/format.hpp"
#include "oxfric/common/log.hpp"
#include "oxfric/probe/lammps_engine.hpp"

namespace oxfric::probe {

int first_local_minimum(const std::vector<double>& e) {
  for (std::size_t i = 1; i + 1 < e.size(); ++i)
    if (e[i] < e[i - 1] && e[i] <= e[i + 1]) return static_cast<int>(i);
  return -1;
}

double three_point_vertex(const std::vector<double>& s, const std::vector<double>& e, int i) {
  const double h = s[i + 1] - s[i];
  const double denom = e[i - 1] - 2 * e[i] + e[i + 1];
  if (!(denom > 0)) return s[i];
  return s[i] + 0.5 * h * (e[i - 1] - e[i + 1]) / denom;
}

namespace {

void check_inputs(const Crystal& c, const ForceField& ff, const ProbeScene& scene) {
  double q = 0;
  for (const auto& site : c.sites) q += ff.species_for(site.element, "crystal " + c.path).charge_e;
  // A non-neutral cell makes the slab energy depend on its size and the Coulomb sum ill-defined.
  if (std::abs(q) > 1e-6)
    throw InputError(ff.path, "species",
                     "the cell of " + c.path + " is not neutral with these charges (net " +
                         format_number(q, 6) + " e per cell)");
  if (c.sites.empty()) throw InputError(c.path, "_atom_site_label", "no atoms");
  (void)scene;
}

// Progress line every ~10 % of a scan.
struct Progress {
  std::string what;
  int total;
  Stopwatch clock;
  int next = 0;
  void tick(int done) {
    if (done < next && done != total) return;
    next = done + std::max(1, total / 10);
    const double t = clock.seconds();
    const double eta = done > 0 ? t / done * (total - done) : 0;
    log_info(strprintf("%s: %d/%d points, %.1f s, ETA %.1f s", what.c_str(), done, total, t, eta));
  }
};

LateralResult lateral_scan(LammpsEnergy& engine, const ProbeScene& scene, int axis, double dz) {
  LateralResult r;
  r.curve.name = axis == 0 ? "x" : "y";
  const int half = static_cast<int>(std::floor(scene.lateral_half_range / scene.lateral_step + 1e-6));
  Progress p{r.curve.name + " scan", 2 * half + 1, {}};
  for (int i = -half; i <= half; ++i) {
    const double s = i * scene.lateral_step;
    Eigen::Vector3d d(0, 0, dz);
    d[axis] = s;
    r.curve.displacement.push_back(s);
    r.curve.energy.push_back(engine.energy_at(d));
    p.tick(i + half + 1);
  }
  r.fit = fit_quadratic_window(r.curve.displacement, r.curve.energy, 0.0, scene.fit_window);
  for (double w : scene.fit_windows)
    r.windows.push_back({w, fit_quadratic_window(r.curve.displacement, r.curve.energy, 0.0, w)});
  return r;
}

}  // namespace

ProbeResult run_probe(const ProbeScene& scene, const std::string& forcefield_path,
                      const std::string& lammps_log) {
  Stopwatch total;
  ProbeResult res;
  res.scene = scene;
  res.crystal = read_crystal(scene.cif_path);
  res.forcefield = read_forcefield(forcefield_path);
  res.interaction = scene.interaction_override
                        ? read_interaction(*scene.interaction_override, &res.forcefield.interaction)
                        : res.forcefield.interaction;
  check_inputs(res.crystal, res.forcefield, scene);
  const Interaction& in = res.interaction;

  SlabOptions so;
  so.reference_gap = scene.z_scan.start;
  so.max_gap = scene.z_scan.stop;
  so.lateral_reach = scene.lateral_half_range;
  // Atoms beyond every cut-off (plus the skin, so neighbour lists see the same
  // pairs) from all positions the upper object takes cannot contribute.
  so.trim_cutoff = (in.is_cutoff() && scene.trim_lower) ? in.max_cutoff() + 0.01 : 0.0;
  res.system = build_slabs(res.crystal, res.forcefield, scene, so);
  log_info(strprintf("slabs: lower %ld atoms (%ld before trimming to the reach of the upper object, "
                     "%.1f %% kept), upper %ld atoms; Coulomb %s, cut-offs LJ %.2f A / Coulomb %.2f A",
                     res.system.lower_atoms, res.system.lower_atoms_full,
                     100.0 * res.system.lower_atoms / res.system.lower_atoms_full,
                     res.system.upper_atoms, to_string(in.coulomb), in.lj_cutoff_A,
                     in.coulomb_cutoff_A));

  // The output folder is made only now, after every input has been checked.
  if (lammps_log != "none" && std::filesystem::path(lammps_log).has_parent_path())
    std::filesystem::create_directories(std::filesystem::path(lammps_log).parent_path());
  EngineOptions eo;
  eo.log_path = lammps_log;
  eo.neighbor_skin = scene.neighbor_skin;
  eo.exclude_intra = in.is_cutoff();
  LammpsEnergy engine(res.system, res.forcefield, in, eo);
  res.lammps_version = engine.version();
  res.mpi_ranks = mpi_size();
  res.setup_time_s = total.seconds();
  Stopwatch scans;

  // z scan: gap from start upwards, every step; optionally stop a given number of
  // points past the first minimum (the rest of the curve is not needed for k).
  const int nz = scene.z_scan.points();
  Progress pz{"z scan", nz, {}};
  res.z_curve.name = "z";
  int found = -1;
  for (int i = 0; i < nz; ++i) {
    const double g = scene.z_scan.start + i * scene.z_scan.step;
    res.z_curve.displacement.push_back(g);
    res.z_curve.energy.push_back(engine.energy_at(Eigen::Vector3d(0, 0, g - scene.z_scan.start)));
    pz.tick(i + 1);
    if (found < 0) found = first_local_minimum(res.z_curve.energy);
    if (found >= 0 && scene.z_scan.stop_after_minimum > 0 &&
        i >= found + scene.z_scan.stop_after_minimum)
      break;
  }
  if (found < 0) {
    const auto& e = res.z_curve.energy;
    throw InputError(scene.path, "z_scan",
                     "no minimum of the interaction energy between " +
                         format_number(scene.z_scan.start) + " and " +
                         format_number(scene.z_scan.stop) + " A (E = " + format_number(e.front(), 6) +
                         " eV at start, " + format_number(e.back(), 6) +
                         " eV at stop): widen the range");
  }
  res.z_grid_min_index = found;
  res.E_min = res.z_curve.energy[found];
  res.z_min_three_point = three_point_vertex(res.z_curve.displacement, res.z_curve.energy, found);
  // A local fit over +-5 grid points gives the vertex's statistical error and k_z;
  // the spread between the two estimates is part of the reported error.
  const double w = 5 * scene.z_scan.step;
  res.z_fit = fit_quadratic_window(res.z_curve.displacement, res.z_curve.energy,
                                   res.z_curve.displacement[found], w);
  res.z_min = res.z_min_three_point;
  const double spread = res.z_fit.vertex() - res.z_min_three_point;
  res.z_min_error = std::sqrt(spread * spread + std::pow(res.z_fit.vertex_error(), 2));
  log_info(strprintf("z: first minimum at gap %.3f +- %.3f A (grid %.2f A), E = %.6g eV",
                     res.z_min, res.z_min_error, res.z_curve.displacement[found], res.E_min));

  const double dz = res.z_min - scene.z_scan.start;
  res.nearest_distance_at_min = res.system.nearest_pair_distance(Eigen::Vector3d(0, 0, dz));
  res.x = lateral_scan(engine, scene, 0, dz);
  res.y = lateral_scan(engine, scene, 1, dz);
  log_info(strprintf("k_x = %.6g +- %.2g eV/A^2 (R^2 %.6f), k_y = %.6g +- %.2g eV/A^2 (R^2 %.6f)",
                     res.x.fit.k(), res.x.fit.k_error(), res.x.fit.r2, res.y.fit.k(),
                     res.y.fit.k_error(), res.y.fit.r2));
  res.evaluations = engine.evaluations();
  res.scan_time_s = scans.seconds();
  res.wall_time_s = total.seconds();
  return res;
}

}  // namespace oxfric::probe
