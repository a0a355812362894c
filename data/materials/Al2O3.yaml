# alpha-Al2O3 (corundum) for the coarsegrain stage. Values as the paper gives them where it
# gives them; every other value names its source. Units are checked when read.
schema: oxfric/material
version: 1
name: alpha-Al2O3
formula: Al2O3
metal: Al
description: corundum, R-3c, hexagonal setting, Z = 6
cell:
  metal_atoms: 12        # Z = 6 formula units per hexagonal cell
  oxygen_atoms: 18
  note: "M_CG = n_x n_y n_z (12 m_Al + 18 m_O), paper sec. 2.1"
atomic_mass:
  # IUPAC CIAAW standard atomic weights (Prohaska et al., Pure Appl. Chem. 94, 573 (2022)).
  metal: {value: 26.9815384, unit: u, source: "IUPAC CIAAW 2021 standard atomic weight of Al, 26.9815384(3)"}
  O: {value: 15.999, unit: u, source: "IUPAC CIAAW 2021 conventional atomic weight of O (interval [15.99903, 15.99977])"}
lattice:
  source: "paper sec. 2.1, its ref. [10]"
  a:  {value: 4.7589, unit: A}
  b1: {value: -2.37945, unit: A}
  b2: {value: 4.121328, unit: A}
  c:  {value: 12.991, unit: A}
density: {value: 3.97, unit: g/cm^3, source: "paper sec. 2.4"}
shear_modulus: {value: 163.4, unit: GPa, source: "paper sec. 2.4, its ref. [18]"}
# The paper gives no bulk modulus; the SPH equation of state needs one. 251 GPa is the
# Voigt-Reuss-Hill average (Voigt 251.4, Reuss 250.9 GPa) of the single-crystal elastic
# constants of sapphire, c11 = 496.8, c33 = 498.1, c12 = 163.6, c13 = 110.9 GPa (c44, c14 do
# not enter), J. B. Wachtman Jr., W. E. Tefft, D. G. Lam Jr., R. P. Stinchfield,
# J. Res. Natl. Bur. Stand. 64A, 213 (1960). K_V = (2(c11 + c12) + c33 + 4 c13)/9,
# K_R = ((c11 + c12) c33 - 2 c13^2)/(c11 + c12 + 2 c33 - 4 c13).
bulk_modulus: {value: 251, unit: GPa, source: "VRH average of Wachtman et al., J. Res. NBS 64A, 213 (1960) elastic constants (not in the paper)"}
