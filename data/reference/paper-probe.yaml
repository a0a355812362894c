# What the paper reports for its own MD probe (methods.md, sec. 2.3 and Table 1).
# A reference to compare against and report, never a target to fit.
schema: oxfric/paper-reference
version: 1
source: "Le Van Sang et al., SPH friction of CG alpha-Al2O3 and alpha-Fe2O3 contacts, sec. 2.3"
materials:
  Al2O3:
    z_min: {value: 1.67, unit: A, note: "first minimum of the z scan; which distance it is is not stated"}
    k_x: {value: 0.5055, unit: eV/A^2, note: "stated in sec. 2.3, error < 1 %"}
    k_y: {value: 1.4943, unit: eV/A^2, note: "stated in sec. 2.3, error < 1 %"}
  Fe2O3:
    z_min: {value: 1.34, unit: A, note: "first minimum of the z scan"}
    k_x: {value: 0.83800, unit: eV/A^2, note: "not stated; implied by Table 1: K_x n_x / 16.0 (F1000: 13.40801e-3 N/m x 1000 / 16.0)"}
    k_y: {value: 0.27685, unit: eV/A^2, note: "not stated; implied by Table 1: K_y n_y / 16.0 (F1000: 4.42967e-3 N/m x 1000 / 16.0)"}
