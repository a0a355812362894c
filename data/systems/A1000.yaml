# System A1000 of the paper (Tables 1 and 3): alpha-Al2O3, 1000 x 1000 x 550 unit cells per particle.
schema: oxfric/system
version: 1
name: A1000
material: Al2O3                 # data/materials/Al2O3.yaml
description: "paper Table 1 (n, K) and Table 3 (N)"
coarse_graining: {n_x: 1000, n_y: 1000, n_z: 550}   # unit cells lumped into one particle (Table 1)
slider:    {N_x: 60, N_y: 60, N_z: 10}       # particle-lattice cells (Table 3)
substrate: {N_x: 150, N_y: 150, N_z: 10}
# Prandtl-Tomlinson (oxide-functionalised cantilever) spring, paper Table 1
cantilever_K: {value: 60, unit: mN/m, source: "Gan et al. [16] (paper Table 1)"}
# K_z = ratio * K_x for each ratio: the paper's scan 0.01-0.12 in steps of 0.01 (Fig. 4 caption)
kz_over_kx: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.10, 0.11, 0.12]
