# Small probe scene: the default for 'make all' (well under 2 minutes on 2 cores).
# Sizes are in orthorhombic cells (a x a*sqrt(3) x c, 60 atoms = 2 hexagonal cells).
schema: oxfric/probe-scene
version: 1
name: small
description: "alpha-Al2O3 / CLAYFF, upper 4x2x1 cells (480 atoms) on lower 12x6x2 (8640 atoms)"
cif: ../crystals/corundum.cif
forcefield: ../forcefields/clayff.yaml
upper_cells: [4, 2, 1]
lower_cells: [12, 6, 2]
# Gap between the facing atom planes (lowest upper atom - highest lower atom), A.
z_scan: {start: 0.30, stop: 4.00, step: 0.01}
# x and y scans at the refined z_min, centred on the bulk registry, A.
lateral_scan: {half_range: 1.00, step: 0.02}
fit_window: 0.50          # half-width (A) of the window k_x, k_y are reported from
fit_windows: [0.10, 0.20, 0.30, 0.50, 0.75, 1.00]
trim_lower: true
neighbor_skin: 2.0
