# MuJoCo scenario "heights": the terrain scenario `heights` (../heights.yaml) unchanged, on MuJoCo's plant (docs/mujoco.md).
# Run with `rcbf stress --scenario-dir config/terrain/mujoco`; the numbers: docs/results.md "Stones at different heights".
base: ../heights.yaml
plant: {kind: mujoco}
