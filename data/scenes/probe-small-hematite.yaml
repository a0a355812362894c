# Small probe scene: the default for 'make all' (seconds on 2 cores).
# Sizes are in orthorhombic cells (a x a*sqrt(3) x c, 60 atoms = 2 hexagonal cells).
# k is extensive (it grows with the contact area), and the paper's k belongs to its
# 6000-atom upper object. This scene keeps that object's contact area (10 x 5 cells =
# 100 hexagonal surface cells) and so gives the paper-size k: with a rigid flake over a
# laterally periodic lower slab, k per surface cell is independent of the lateral sizes,
# and atoms farther than the 12 A cut-off from the interface do not interact, so one cell
# (13 A) of upper thickness and a lower slab just wider than the flake plus the reach
# are enough (docs/probe.md, "Error against run time").
schema: oxfric/probe-scene
version: 1
name: small-hematite
description: "alpha-Fe2O3 / CLAYFF, upper 10x5x1 cells (3000 atoms) on lower 16x9x2 (17280 atoms)"
cif: ../crystals/hematite.cif
forcefield: ../forcefields/clayff.yaml
upper_cells: [10, 5, 1]
lower_cells: [16, 9, 2]
# Gap between the facing atom planes (lowest upper atom - highest lower atom), A.
z_scan: {start: 0.30, stop: 4.00, step: 0.01}
# x and y scans at the refined z_min, centred on the bulk registry, A.
lateral_scan: {half_range: 1.00, step: 0.02}
fit_window: 0.50          # half-width (A) of the window k_x, k_y are reported from
fit_windows: [0.10, 0.20, 0.30, 0.50, 0.75, 1.00]
trim_lower: true
neighbor_skin: 2.0
