# The stepping-stone experiment (paper section V) scaled to compact.urdf (legs 0.66 m, 34.8 kg),
# written by `rcbf robot init --model models/compact.urdf --out robots/compact/paper --design-load 10`; keys: docs/experiment.md, what is scaled: docs/model.md "Your own robot".
controller:
  eps: 0.10000000000000001
  p: 100
  p1: 100
  p2: 100
  gamma: 800
  gamma_b: 800
  reciprocal: false
  torque_limit: 150
  contact_normal_min: 0.14999999999999999
  contact_friction: 0.69999999999999996
  post_impact_correction: true
  project_velocity: true
barriers:
  R1: 0.41000000000000003
  clearance: 0.0050000000000000001
  angle2_deg: 75.000000000000014
  inset: 0.0050000000000000001
  exit_line: true
terrain:
  stones: 10
  step_min: 0.28999999999999998
  step_max: 0.45500000000000002
  width: 0.050000000000000003
load:
  min: 5
  max: 15
model: models/compact.urdf
rotor_inertia: false
bounds: robots/compact/paper/bounds.yaml
gaits:
  - robots/compact/paper/gaits/rabbit_0.24.yaml
  - robots/compact/paper/gaits/rabbit_0.29.yaml
  - robots/compact/paper/gaits/rabbit_0.33.yaml
  - robots/compact/paper/gaits/rabbit_0.37.yaml
  - robots/compact/paper/gaits/rabbit_0.41.yaml
  - robots/compact/paper/gaits/rabbit_0.45.yaml
  - robots/compact/paper/gaits/rabbit_0.49.yaml
adaptive:
  grid: robots/compact/paper/grid
  masses: [0, 5, 10, 15, 20]
  positions: [0, 0.17000000000000001, 0.33000000000000002, 0.5]
  estimate_after: 0.25
  mid_step_switch: true
  estimated_model: false
  oracle: false
failure:
  normal_min: 0.10000000000000001
  friction: 0.80000000000000004
  hip_height_min: 0.41000000000000003
  torso_angle_max: 0.80000000000000004
  time_limit: 15
  slip_max: 0.0050000000000000001
simulation:
  control_period: 0.001
plant:
  kind: rigid
  timestep: 0.00050000000000000001
  solver: newton
  solver_iterations: 100
  solver_tolerance: 1e-10
  integrator: euler
  cone: elliptic
  friction: 0.90000000000000002
  solref: [0.0050000000000000001, 1]
  solimp: [0.90000000000000002, 0.94999999999999996, 0.001, 0.5, 2]
  impratio: 1
  foot_radius: 0.02
  touchdown_force: 15

