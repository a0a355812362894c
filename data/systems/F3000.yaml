# System F3000 of the paper (Tables 1 and 3): alpha-Fe2O3, 3000 x 3000 x 550 unit cells per particle.
schema: oxfric/system
version: 1
name: F3000
material: Fe2O3                 # data/materials/Fe2O3.yaml
description: "paper Table 1 (n, K) and Table 3 (N)"
coarse_graining: {n_x: 3000, n_y: 3000, n_z: 550}   # unit cells lumped into one particle (Table 1)
slider:    {N_x: 20, N_y: 20, N_z: 10}       # particle-lattice cells (Table 3)
substrate: {N_x: 50, N_y: 50, N_z: 10}
# Prandtl-Tomlinson (oxide-functionalised cantilever) spring, paper Table 1
cantilever_K: {value: 70, unit: mN/m, source: "Lower et al. [17] (paper Table 1)"}
# K_z = ratio * K_x for each ratio: the paper's scan 0.01-0.12 in steps of 0.01 (Fig. 4 caption)
kz_over_kx: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.10, 0.11, 0.12]
