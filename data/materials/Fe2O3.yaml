# alpha-Fe2O3 (hematite) for the coarsegrain stage. Values as the paper gives them where it
# gives them; every other value names its source. Units are checked when read.
schema: oxfric/material
version: 1
name: alpha-Fe2O3
formula: Fe2O3
metal: Fe
description: hematite, R-3c, hexagonal setting, Z = 6
cell:
  metal_atoms: 12        # Z = 6 formula units per hexagonal cell
  oxygen_atoms: 18
  note: "M_CG = n_x n_y n_z (12 m_Fe + 18 m_O), paper sec. 2.1"
atomic_mass:
  # IUPAC CIAAW standard atomic weights (Prohaska et al., Pure Appl. Chem. 94, 573 (2022)).
  metal: {value: 55.845, unit: u, source: "IUPAC CIAAW 2021 standard atomic weight of Fe, 55.845(2)"}
  O: {value: 15.999, unit: u, source: "IUPAC CIAAW 2021 conventional atomic weight of O (interval [15.99903, 15.99977])"}
lattice:
  source: "paper sec. 2.1, its ref. [11]"
  a:  {value: 5.038, unit: A}
  b1: {value: -2.519, unit: A}
  b2: {value: 4.363036, unit: A}
  c:  {value: 13.772, unit: A}
density: {value: 5.26, unit: g/cm^3, source: "paper sec. 2.4"}
shear_modulus: {value: 54, unit: GPa, source: "paper sec. 2.4, its ref. [19]"}
# The paper gives no bulk modulus; the SPH equation of state needs one. 207(3) GPa: static
# compression of synthetic hematite to 25 GPa, second-order Birch-Murnaghan fit (isothermal
# K0), P. Schouwink et al., Am. Mineral. 96, 1781 (2011), doi:10.2138/am.2011.3775.
bulk_modulus: {value: 207, unit: GPa, source: "Schouwink et al., Am. Mineral. 96, 1781 (2011), K0 = 207(3) GPa (not in the paper)"}
