#pragma once
// A crystal read from a CIF file with gemmi and expanded by its space group to
// the full conventional cell; and the orthorhombic a x a*sqrt(3) x c supercell
// (two hexagonal cells) used to build slabs with an orthogonal LAMMPS box.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace oxfric::probe {

struct CrystalSite {
  std::string element;      // "Al", "Fe", "O", ...
  Eigen::Vector3d frac;     // fractional coordinates in [0, 1)
  double mass_amu = 0;      // standard atomic weight (gemmi's table)
};

struct Crystal {
  std::string path, hash, name, spacegroup;
  double a = 0, b = 0, c = 0, alpha = 0, beta = 0, gamma = 0;  // Å, degrees
  std::vector<CrystalSite> sites;                               // whole conventional cell

  Eigen::Matrix3d cell_matrix() const;  // columns: lattice vectors a, b, c (Å, a along x)
  double volume_A3() const;
  double mass_amu() const;
  double density_g_cm3() const;
  int count(const std::string& element) const;
  std::vector<std::string> elements() const;  // distinct, in order of first appearance
  // Shortest distance between an atom of element e1 and one of e2 (periodic), Å.
  double shortest_distance(const std::string& e1, const std::string& e2) const;
  // The sorted distinct distances from one e1 atom to its e2 neighbours below r_max (Å).
  std::vector<double> neighbour_distances(const std::string& e1, const std::string& e2,
                                          double r_max) const;
};

// Reads a CIF; InputError naming the file (and the CIF tag) when it is missing,
// malformed, lacks a cell or sites, or names a space group gemmi does not know.
Crystal read_crystal(const std::string& cif_path);

// Atoms of the orthorhombic cell (|A| = a, |B| = a*sqrt(3), |C| = c) of a hexagonal
// crystal (a = b, gamma = 120); InputError otherwise.
struct OrthoCell {
  double lx = 0, ly = 0, lz = 0;               // Å
  std::vector<std::string> element;
  std::vector<Eigen::Vector3d> position;       // Cartesian, Å, inside [0,lx)x[0,ly)x[0,lz)
  std::vector<double> mass_amu;
};
OrthoCell orthorhombic_cell(const Crystal& crystal);

}  // namespace oxfric::probe
