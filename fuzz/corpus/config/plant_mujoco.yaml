base: experiment.yaml
plant: {kind: mujoco, friction: 0.9, solref: [0.005, 5]}
