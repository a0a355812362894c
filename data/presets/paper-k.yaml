# The paper's own atomistic spring constants k_x, k_y (its sec. 2.3), for running the
# coarsegrain stage without a probe run: oxfric coarsegrain --k data/presets/paper-k.yaml ...
# These are the paper's published inputs, not results of this project (those are in the
# probe stage's probe.yaml).
schema: oxfric/k-preset
version: 1
description: "k_x, k_y of the paper (Sang et al., sec. 2.3 and Table 1)"
materials:
  Al2O3:
    name: alpha-Al2O3
    # Printed in the text of sec. 2.3. Error: the paper says "Error of each spring constant
    # is less than 1 % of its value"; 1 % is used as the (upper-bound) error.
    k_x: {value: 0.5055, error: 0.005055, unit: eV/A^2, source: "paper sec. 2.3 (text)"}
    k_y: {value: 1.4943, error: 0.014943, unit: eV/A^2, source: "paper sec. 2.3 (text)"}
  Fe2O3:
    name: alpha-Fe2O3
    # The paper prints no k for Fe2O3. These are implied by its Table 1, row F1000 (n_x =
    # n_y = 1000), inverting K = 16.0 k / n with the factor 16.0 N/m per eV/A^2 that Table 1
    # used (docs/coarsegrain.md shows that factor from the Al2O3 rows):
    #   k_x = 13.40801e-3 N/m * 1000 / 16.0 = 0.838000625 eV/A^2   (~0.8380)
    #   k_y =  4.42967e-3 N/m * 1000 / 16.0 = 0.276854375 eV/A^2   (~0.2769)
    # All digits of the quotient are kept so that the F1000 row is reproduced exactly; the
    # F1500 and F3000 rows are then a check. Error: 1 % as for Al2O3 (same statement).
    k_x: {value: 0.838000625, error: 0.00838000625, unit: eV/A^2, source: "implied by paper Table 1, F1000: K_x n_x / 16.0"}
    k_y: {value: 0.276854375, error: 0.00276854375, unit: eV/A^2, source: "implied by paper Table 1, F1000: K_y n_y / 16.0"}
