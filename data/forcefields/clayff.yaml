# CLAYFF: Cygan, Liang & Kalinichev, J. Phys. Chem. B 108, 1255-1266 (2004), Table 1.
# Coulomb + 12-6 Lennard-Jones with Lorentz-Berthelot mixing, the form the paper uses.
# CLAYFF tabulates D0 (= epsilon) and R0 (the LJ minimum, = 2^(1/6) sigma); R0 is given
# here and converted in code. The paper cites Hu et al. (Al2O3) and Kerisit / Olsen et
# al. (Fe2O3) without giving numbers; CLAYFF is our default, not theirs.
schema: oxfric/forcefield
version: 1
name: CLAYFF
source: "Cygan, Liang & Kalinichev, J. Phys. Chem. B 108, 1255 (2004)"
units: {charge: e, epsilon: kcal/mol, distance: A}
mixing: arithmetic
dielectric: 1.0
species:
  O:  {type: ob,  charge: -1.050, epsilon: 0.1554,    R0: 3.5532}
  Al: {type: ao,  charge: 1.575,  epsilon: 1.3298e-6, R0: 4.7943}
  # feo: D0 = 9.0298e-6 kcal/mol as in Table 1 (an erratum gives 9.0298e-7).
  Fe: {type: feo, charge: 1.575,  epsilon: 9.0298e-6, R0: 5.5070}
interaction:
  lj_cutoff: 12.0
  coulomb:
    # Damped shifted force (Fennell & Gezelter, J. Chem. Phys. 124, 234104 (2006)):
    # alpha = 0.2 1/A with a 12 A cut-off is their recommended setting for ionic systems.
    method: dsf
    cutoff: 12.0
    alpha: 0.2
