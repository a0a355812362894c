# TEST-ONLY force field: CLAYFF plus a Cr entry that borrows CLAYFF's octahedral-metal
# charge and Fe's LJ parameters. Not a literature parameter set; it only shows that adding
# an oxide takes a CIF and a force-field entry.
schema: oxfric/forcefield
version: 1
name: CLAYFF+Cr (test only)
source: "CLAYFF (Cygan et al. 2004); Cr entry made up for a test"
units: {charge: e, epsilon: kcal/mol, distance: A}
mixing: arithmetic
species:
  O:  {type: ob,  charge: -1.050, epsilon: 0.1554,    R0: 3.5532}
  Cr: {type: cro, charge: 1.575,  epsilon: 9.0298e-6, R0: 5.5070}
interaction:
  lj_cutoff: 8.0
  coulomb: {method: dsf, cutoff: 8.0, alpha: 0.2}
