format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36557998967285871
  theta_minus: 0.28577110472751577
bezier:
  degree: 5
  coefficients:
    q31: [-0.98613117460652011, -1.1986701118674208, -0.37761888808520483, 0.35781555696040118, -0.14643932490903303, -0.078087686515392829]
    q32: [-0.078087686515392829, -0.28613379957552787, 0.080908929427864706, -0.83384258445011228, -1.5, -0.98613117460652011]
    q41: [0.56731377791615756, 0.75812806873913974, 1.4792996581443002e-17, 0, 1.3072476915617399e-16, 0.053928990534651916]
    q42: [0.053928990534651916, 0.21684063384436927, 1.7999999999999998, 1.8, 1.763707285864889, 0.56731377791615756]
properties:
  dtheta_plus: 0.72756411950587818
  step_length: 0.49999999999999989
  step_height: 0.050000000000000003
  step_duration: 1.3403797721970803
  speed: 0.37302860754189543
  max_abs_torque: 69.629965274008242
  min_normal_force_mg: 1.0934207749424527
  max_friction_ratio: 0.39144197480105708
  swing_clearance_mid: 0.23005519641899391
  cost_of_transport: 0.36455443903633711
  torque_cost: 2893.1250731034665
  zero_dynamics_eigenvalue: 0.54687294193943814
  impact_friction_ratio: 0.29022467296230553
  liftoff_velocity: 0.24986880322072472
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2893.12
  max_constraint_violation: 2.56168e-06
  feasible: true
  evaluations: 513
  seconds: 0.087285
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.56168e-06
  constraint.eigenvalue: -0.353127
  constraint.phase_velocity: -0.666228
  constraint.torque_q31: -0.78652
  constraint.torque_q32: -0.941337
  constraint.torque_q41: -0.88542
  constraint.torque_q42: -0.982035
  constraint.normal_force: -0.89342
  constraint.friction+: -0.118699
  constraint.friction-: -0.43758
  constraint.torso: -0.315647
  constraint.clearance: -4.09137e-10
  constraint.corner_current_back: -4.24857
  constraint.corner_target_near: -7.66257e-10
  constraint.clearance_mid: -3.6011
  constraint.swing_descent: -9.85832
  constraint.impact_friction+: -0.758909
  constraint.impact_friction-: -0.201462
  constraint.liftoff: -0.211561
  constraint.speed_min: -0.24346
