# MuJoCo scenario "stairs": the terrain scenario `stairs` (../stairs.yaml) unchanged, on MuJoCo's plant (docs/mujoco.md).
base: ../stairs.yaml
plant: {kind: mujoco}
