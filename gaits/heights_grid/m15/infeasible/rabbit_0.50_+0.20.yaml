format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59460084608123942
  theta_minus: 0.12438846672870418
bezier:
  degree: 5
  coefficients:
    q31: [-1.383157866502944, -2.3817943893768492, -0.42176656392446554, 0.16530014680146415, 0.28081670200381414, -0.25146420240649281]
    q32: [-0.25146420240649281, -1.1955146141283381, 1.3590391991726836, -1.499998530065819, -1.4999997648398584, -1.383157866502944]
    q41: [0.92687119528804662, 1.2208047728663787, 3.0214367986725055e-10, 0, 0, 0.10146249271503129]
    q42: [0.10146249271503129, 0.2845092541188185, 1.8, 1.8, 1.8, 0.92687119528804662]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999989
  step_height: 0.20000000000000001
  step_duration: 718989.31280994054
  speed: 6.954206287794589e-07
  max_abs_torque: 100.48726819913232
  min_normal_force_mg: 0.5420576468621735
  max_friction_ratio: 0.86673745898273491
  swing_clearance_mid: 0.21655384130523511
  cost_of_transport: 1.1750583661865783
  torque_cost: 6430028728.1918936
  zero_dynamics_eigenvalue: 0.44865141562388366
  impact_friction_ratio: 0.14755735699204187
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.9132e+09
  max_constraint_violation: 123.7
  feasible: false
  evaluations: 681
  seconds: 0.123537
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -1.01959
  constraint.eigenvalue: -0.451349
  constraint.phase_velocity: 123.7
  constraint.torque_q31: -0.551214
  constraint.torque_q32: -0.770755
  constraint.torque_q41: -0.742912
  constraint.torque_q42: -0.983899
  constraint.normal_force: -0.342058
  constraint.friction+: -0.477918
  constraint.friction-: 0.217243
  constraint.torso: 0.115138
  constraint.clearance: 0.227121
  constraint.corner_current_back: -4.50155
  constraint.corner_target_near: -1.16807
  constraint.clearance_mid: -3.33108
  constraint.swing_descent: -17.6471
  constraint.impact_friction+: -0.640621
  constraint.impact_friction-: -0.348667
  constraint.liftoff: -0.158931
  constraint.speed_min: 0.999997
