format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43126317543676496
  theta_minus: 0.3503441212121195
bezier:
  degree: 5
  coefficients:
    q31: [-1.2604163512796314, -2.052699788892447, -1.0032540402292942, 1.2234098991001823, 0.58576333350605769, 0.05611147316727047]
    q32: [0.05611147316727047, -0.63483971351220692, 1.5, -1.5, -1.5, -1.2604163512796314]
    q41: [1.2000012, 1.5545274831506277, 4.8974094275251767e-12, 4.5541410853492095e-11, 6.5871910447160054e-21, 0.13016014440396514]
    q42: [0.13016014440396514, 0.29539139187164531, 1.8, 1.8, 1.2337220319260973, 1.2000012]
properties:
  dtheta_plus: 0.62665769998422416
  step_length: 0.55000000000000004
  step_height: 0.14999999999999999
  step_duration: 306130.64631988457
  speed: 1.7966185568539567e-06
  max_abs_torque: 145.63286517090762
  min_normal_force_mg: 0.90221047554792899
  max_friction_ratio: 0.47948254572362209
  swing_clearance_mid: 0.21718072025062177
  cost_of_transport: 1.2880570390290549
  torque_cost: 3627915141.6213813
  zero_dynamics_eigenvalue: 0.44020306245175223
  impact_friction_ratio: 0.50000138579369457
  liftoff_velocity: 0.076586842176969636
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15270.3
  max_constraint_violation: 0.0354825
  feasible: false
  evaluations: 1705
  seconds: 0.423742
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0354825
  constraint.eigenvalue: -0.459797
  constraint.phase_velocity: 0.000135756
  constraint.torque_q31: -0.192764
  constraint.torque_q32: -0.662766
  constraint.torque_q41: 0.00693448
  constraint.torque_q42: -0.955419
  constraint.normal_force: -0.589905
  constraint.friction+: -0.131503
  constraint.friction-: 0.00950428
  constraint.torso: 0.00487016
  constraint.clearance: 0.000463979
  constraint.corner_current_back: -3.61487
  constraint.corner_target_near: -3.50278
  constraint.clearance_mid: -3.34361
  constraint.swing_descent: -17.2811
  constraint.impact_friction+: 1.23949e-06
  constraint.impact_friction-: -0.894428
  constraint.liftoff: -0.102766
  constraint.speed_min: -0.147918
