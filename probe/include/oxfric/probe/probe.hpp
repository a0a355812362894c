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

struct Scan2DResult {
  bool done = false;
  std::vector<double> x, y, energy;  // Å, Å, eV
  QuadraticFit2D fit;                // in the scene's fit_radius disc
  QuadraticFit2D::Principal principal;
  int collapsed_points = 0;
};

// Buckingham collapse (forcefield.hpp): which pairs can collapse, and where the scans met it.
struct CollapseReport {
  std::vector<Collapse> pairs;
  int z_points_collapsed = 0;          // a prefix of the z scan (small gaps)
  double z_collapse_below_gap = 0;     // Å: gaps at or below this put a pair inside its barrier
  bool raw_minimum_in_collapse = false;  // the first minimum of the raw curve was inside
  double raw_minimum_gap = 0;          // Å, that unphysical minimum
  int lateral_points_collapsed[2] = {0, 0};
  std::string worst_pair;              // pair that came closest relative to its barrier
  double worst_distance_A = 0, worst_barrier_A = 0;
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
  Scan2DResult scan_2d;
  CollapseReport collapse;
  int lammps_version = 0;
  int mpi_ranks = 1;
  long evaluations = 0;                   // energy points of the scans
  long computed_points = 0;               // of those, computed by this process (the rest replayed)
  long sync_evaluations = 0;              // extra evaluations restoring the lists after a replay
  double wall_time_s = 0, setup_time_s = 0, scan_time_s = 0;
  double persist_time_s = 0;              // writing scan_points.csv (part of scan_time_s)
};

struct ScanState;
// Runs the probe; LAMMPS log to lammps_log. InputError for inputs, RunError otherwise.
// state (scan_state.hpp): the scan points are persisted there, and those it holds replayed;
// Interrupted (signals.hpp) at a point boundary after a stop signal.
ProbeResult run_probe(const ProbeScene& scene, const std::string& forcefield_path,
                      const std::string& lammps_log, ScanState* state = nullptr);

// First local minimum of e (index), or -1 if none strictly inside.
int first_local_minimum(const std::vector<double>& e);
// Vertex of the parabola through (i-1, i, i+1) on a uniform grid of spacing h.
double three_point_vertex(const std::vector<double>& s, const std::vector<double>& e, int i);

}  // namespace oxfric::probe
