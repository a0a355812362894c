#pragma once
// Stage 1: the surface-potential probe. z scan to the first minimum of the
// slab-slab interaction energy, then x and y scans at the refined height, and
// quadratic fits for k_x, k_y (eV/Å^2) with their standard errors.
#include <string>
#include <vector>

#include "oxfric/probe/crystal.hpp"
#include "oxfric/probe/forcefield.hpp"
#include "oxfric/probe/quadratic_fit.hpp"
#include "oxfric/probe/scene.hpp"
#include "oxfric/probe/slabs.hpp"

namespace oxfric::probe {

struct Curve {
  std::string name;                 // "z", "x", "y"
  std::vector<double> displacement; // Å (gap for z; lateral offset for x, y)
  std::vector<double> energy;       // eV
};

struct WindowFit {
  double half_width = 0;
  QuadraticFit fit;
};

struct LateralResult {
  Curve curve;
  QuadraticFit fit;                 // in the scene's fit_window
  std::vector<WindowFit> windows;   // each of the scene's fit_windows
};

struct ProbeResult {
  Crystal crystal;
  ForceField forcefield;
  Interaction interaction;
  ProbeScene scene;
  SlabSystem system;
  Curve z_curve;
  int z_grid_min_index = 0;
  double z_min = 0, z_min_error = 0;      // refined atom-plane gap, Å
  double z_min_three_point = 0;           // parabola through the grid minimum and neighbours
  QuadraticFit z_fit;                     // local fit around the minimum (k_z = 2 c2)
  double E_min = 0;                       // eV at the grid minimum
  double nearest_distance_at_min = 0;     // Å
  LateralResult x, y;
  int lammps_version = 0;
  int mpi_ranks = 1;
  long evaluations = 0;
  double wall_time_s = 0, setup_time_s = 0, scan_time_s = 0;
};

// Runs the probe; LAMMPS log to lammps_log. InputError for inputs, RunError otherwise.
ProbeResult run_probe(const ProbeScene& scene, const std::string& forcefield_path,
                      const std::string& lammps_log);

// First local minimum of e (index), or -1 if none strictly inside.
int first_local_minimum(const std::vector<double>& e);
// Vertex of the parabola through (i-1, i, i+1) on a uniform grid of spacing h.
double three_point_vertex(const std::vector<double>& s, const std::vector<double>& e, int i);

}  // namespace oxfric::probe
