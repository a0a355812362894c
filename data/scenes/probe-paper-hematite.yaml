# The paper's probe (Fig. 1): upper object 6000 atoms, lower object 384000 atoms.
# Sizes in orthorhombic cells (a x a*sqrt(3) x c, 60 atoms = 2 hexagonal cells):
# upper 10 x 5 x 2 = 100 cells = 6000 atoms, lower 40 x 20 x 8 = 6400 cells = 384000 atoms.
# Steps as in the paper: 0.01 A in z, 0.02 A in x and y (~1000 energy points in all).
schema: oxfric/probe-scene
version: 1
name: paper-hematite
description: "alpha-Fe2O3 / CLAYFF at the paper's size"
cif: ../crystals/hematite.cif
forcefield: ../forcefields/clayff.yaml
upper_cells: [10, 5, 2]
lower_cells: [40, 20, 8]
z_scan: {start: 0.30, stop: 5.00, step: 0.01}
lateral_scan: {half_range: 2.50, step: 0.02}
fit_window: 0.50
fit_windows: [0.10, 0.20, 0.30, 0.50, 0.75, 1.00, 1.50, 2.50]
trim_lower: true
neighbor_skin: 2.0
