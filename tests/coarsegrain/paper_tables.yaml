# The paper's Tables 1-3 as printed (Sang et al., the method section). These are
# the paper's published inputs, the reference the coarsegrain tests compare with; they are
# not results of this project and nothing in the code reads them.
# Units as printed: M_CG in 1e-6 ug (= 1e-15 kg), K, K_x, K_y in 1e-3 N/m, L in um.
table1:
  A1000: {n_x: 1000, n_y: 1000, n_z: 550, M_CG: 0.55881, K: 60, K_x: 8.08808, K_y: 23.91018}
  A1500: {n_x: 1500, n_y: 1500, n_z: 550, M_CG: 1.25732, K: 60, K_x: 5.39205, K_y: 15.94012}
  A3000: {n_x: 3000, n_y: 3000, n_z: 550, M_CG: 5.02929, K: 60, K_x: 2.69602, K_y: 7.97006}
  F1000: {n_x: 1000, n_y: 1000, n_z: 550, M_CG: 0.87535, K: 70, K_x: 13.40801, K_y: 4.42967}
  F1500: {n_x: 1500, n_y: 1500, n_z: 550, M_CG: 1.96953, K: 70, K_x: 8.93867, K_y: 2.95311}
  F3000: {n_x: 3000, n_y: 3000, n_z: 550, M_CG: 7.87815, K: 70, K_x: 4.46933, K_y: 1.47655}
# One row per oxide (slider/substrate).
table2:
  Al2O3: {slider: {L_x: 41.759, L_y: 24.109, L_z: 6.431}, substrate: {L_x: 106.004, L_y: 61.201, L_z: 6.431}}
  Fe2O3: {slider: {L_x: 44.207, L_y: 25.523, L_z: 6.817}, substrate: {L_x: 112.221, L_y: 64.791, L_z: 6.817}}
table3:
  A1000: {slider: {N_x: 60, N_y: 60, N_z: 10, N_CG: 36000}, substrate: {N_x: 150, N_y: 150, N_z: 10, N_CG: 225000}}
  A1500: {slider: {N_x: 40, N_y: 40, N_z: 10, N_CG: 16000}, substrate: {N_x: 100, N_y: 100, N_z: 10, N_CG: 100000}}
  A3000: {slider: {N_x: 20, N_y: 20, N_z: 10, N_CG: 4000}, substrate: {N_x: 50, N_y: 50, N_z: 10, N_CG: 25000}}
  F1000: {slider: {N_x: 60, N_y: 60, N_z: 10, N_CG: 36000}, substrate: {N_x: 150, N_y: 150, N_z: 10, N_CG: 225000}}
  F1500: {slider: {N_x: 40, N_y: 40, N_z: 10, N_CG: 16000}, substrate: {N_x: 100, N_y: 100, N_z: 10, N_CG: 100000}}
  F3000: {slider: {N_x: 20, N_y: 20, N_z: 10, N_CG: 4000}, substrate: {N_x: 50, N_y: 50, N_z: 10, N_CG: 25000}}
