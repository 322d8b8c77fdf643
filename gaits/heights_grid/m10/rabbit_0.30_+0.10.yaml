format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27089714098258699
  theta_minus: 0.14989328229112409
bezier:
  degree: 5
  coefficients:
    q31: [-1.176531370990795, -1.8499665286370375, -0.55124892159470473, -0.36179401122262805, -0.054442232953702055, -0.4840313140237531]
    q32: [-0.4840313140237531, -1.3576707479488284, 0.7213551127291542, -1.5, -1.5, -1.176531370990795]
    q41: [1.0630241378828009, 1.5058324196738089, 0, 0.22901450964776063, 1.9999999999999999e-06, 0.51960487049613935]
    q42: [0.51960487049613935, 1.4197261608784504, 1.8, 1.7989732958625999, 1.8, 1.0630241378828009]
properties:
  dtheta_plus: 0.26642379147833695
  step_length: 0.29999999999999993
  step_height: 0.10000000000000001
  step_duration: 0.99999715176759096
  speed: 0.30000085447215635
  max_abs_torque: 94.441044231661891
  min_normal_force_mg: 0.64990518117264706
  max_friction_ratio: 0.21304943697846909
  swing_clearance_mid: 0.3147854134362344
  cost_of_transport: 1.2283943046625645
  torque_cost: 12675.251074931544
  zero_dynamics_eigenvalue: 0.42918987784233575
  impact_friction_ratio: 0.20964978917289923
  liftoff_velocity: 0.10601864661401217
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 12675.2
  max_constraint_violation: 6.84437e-06
  feasible: true
  evaluations: 4118
  seconds: 1.01957
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 2.97198e-06
  constraint.eigenvalue: -0.47081
  constraint.phase_velocity: -0.774532
  constraint.torque_q31: -0.787246
  constraint.torque_q32: -0.955941
  constraint.torque_q41: -0.603997
  constraint.torque_q42: -0.992074
  constraint.normal_force: -0.449906
  constraint.friction+: -0.34979
  constraint.friction-: -0.300116
  constraint.torso: -8.38044e-05
  constraint.clearance: 8.2151e-07
  constraint.corner_current_back: -4.88406
  constraint.corner_target_near: -1.73157
  constraint.clearance_mid: -5.29571
  constraint.swing_descent: -28.1152
  constraint.impact_friction+: -0.284172
  constraint.impact_friction-: -0.69455
  constraint.liftoff: -0.21883
  constraint.speed_min: 6.84437e-06
