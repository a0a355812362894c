#pragma once
// Two rigid slabs of whole orthorhombic cells: the lower one fixed, periodic in x
// and y (box = its lateral size), and the upper object centred over it in bulk
// registry, its lowest atom plane 'gap' above the lower's highest.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "oxfric/probe/crystal.hpp"
#include "oxfric/probe/forcefield.hpp"
#include "oxfric/probe/scene.hpp"

namespace oxfric::probe {

enum Body : int { lower = 0, upper = 1 };

struct SlabSystem {
  // per-atom data (structure of arrays)
  std::vector<Eigen::Vector3d> position;  // Å, upper at the reference gap
  std::vector<int> type;                  // 1-based LAMMPS type (index into species + 1)
  std::vector<int> body;                  // Body
  std::vector<double> charge;             // e
  // per-type data
  std::vector<std::string> species;       // element of each type
  std::vector<double> type_mass_amu;
  // geometry
  double box_x = 0, box_y = 0;            // periodic lengths, Å
  double box_zlo = 0, box_zhi = 0;        // non-periodic z extent, Å
  double reference_gap = 0;               // atom-plane gap of the stored upper positions, Å
  double lower_top_atom = 0;              // highest lower atom z, Å
  double lower_top_face = 0;              // top cell face of the lower slab, Å
  double lower_top_oxygen = 0;            // highest lower O z, Å
  double upper_bottom_atom = 0;           // lowest upper atom z at the reference gap
  double upper_bottom_face = 0;           // bottom cell face of the upper object
  double upper_bottom_oxygen = 0;         // lowest upper O z
  long lower_atoms_full = 0;              // before trimming
  long lower_atoms = 0, upper_atoms = 0;
  int upper_surface_hex_cells = 0;        // hexagonal cells in the contact plane of the upper object

  long size() const { return static_cast<long>(position.size()); }
  // Gap between cell faces and between O planes, for an atom-plane gap g.
  double cell_face_gap(double g) const { return g - reference_gap + (upper_bottom_face - lower_top_face); }
  double oxygen_gap(double g) const {
    return g - reference_gap + (upper_bottom_oxygen - lower_top_oxygen);
  }
  // Shortest 3D distance between an upper and a lower atom (periodic in x, y) with
  // the upper object displaced by d from its stored position.
  double nearest_pair_distance(const Eigen::Vector3d& d) const;
};

struct SlabOptions {
  double reference_gap = 1.0;   // Å
  double max_gap = 5.0;         // Å, largest gap the scan reaches (sizes the box)
  double lateral_reach = 0;     // Å, largest lateral displacement of the scan
  double trim_cutoff = 0;       // Å; > 0 drops lower atoms farther than this from any upper position
};

// Builds the two slabs; InputError (naming the force field) if a species is missing.
SlabSystem build_slabs(const Crystal& crystal, const ForceField& ff, const ProbeScene& scene,
                       const SlabOptions& opt);

}  // namespace oxfric::probe
