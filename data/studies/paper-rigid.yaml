# The paper's whole study (data/studies/paper.yaml: six systems, Kz/Kx 0.01-0.12, x and y, 144 runs)
# with rigid bodies (body_model: rigid, docs/sph.md): each body one rigid translation under its PT
# springs, eq. (4) and the interface springs. For these scenes the bodies are ~1e7 times stiffer
# than the interface (the elastic share reported by elastic runs is ~1e-4), so the interface
# forces, F_nor and the COF agree with the elastic model to that share at a small fraction of
# the cost; the elastic study stays the paper's method (paper.yaml).
schema: oxfric/study
version: 1
name: paper-rigid
description: "six systems, Kz/Kx 0.01-0.12, x and y (144 runs), default scene, rigid bodies"
k_source: {preset: ../presets/paper-k.yaml}   # the paper's own k_x, k_y
systems:
  - ../systems/A1000.yaml
  - ../systems/A1500.yaml
  - ../systems/A3000.yaml
  - ../systems/F1000.yaml
  - ../systems/F1500.yaml
  - ../systems/F3000.yaml
scene: ../scenes/sph-default.yaml
ratios: {from: 0.01, to: 0.12, step: 0.01}
directions: [x, y]
set:
  body_model: rigid
report:
  cof_errors: [1.0e-3, 1.0e-4]
