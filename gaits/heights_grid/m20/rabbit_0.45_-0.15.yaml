format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12260277264999719
  theta_minus: 0.50138033748326827
bezier:
  degree: 5
  coefficients:
    q31: [-0.083415681633762423, 0.13551133457843553, -0.091527307598555624, 0.24373579812975418, 0.17792659812662232, 0.18348386286947985]
    q32: [0.18348386286947985, 0.061532477823637466, -0.83844507997943007, -0.58194515719030371, -0.3958866177230157, -0.083415681633762423]
    q41: [0.11012525399124912, -0.10779220854241253, 4.025237877334119e-18, 0.11961298742804405, 0.53981899187569782, 0.82429238525129545]
    q42: [0.82429238525129545, 1.2220703155027166, 1.8, 1.8, 1.0811854126390192, 0.11012525399124912]
properties:
  dtheta_plus: 0.86300730437444928
  step_length: 0.44999999999999996
  step_height: -0.14999999999999999
  step_duration: 0.64218488197101042
  speed: 0.70073278370996273
  max_abs_torque: 25.545642287924323
  min_normal_force_mg: 0.19598832733550667
  max_friction_ratio: 0.28029654208864302
  swing_clearance_mid: 0.22617509392272372
  cost_of_transport: 0.26573511115186949
  torque_cost: 199.84800432818099
  zero_dynamics_eigenvalue: 0.28818901389068091
  impact_friction_ratio: 0.18285635985079127
  liftoff_velocity: 0.72731191854228805
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 199.847
  max_constraint_violation: 8.98939e-06
  feasible: true
  evaluations: 809
  seconds: 0.137821
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: -8.98939e-06
  constraint.eigenvalue: -0.611811
  constraint.phase_velocity: -8.13625
  constraint.torque_q31: -0.996575
  constraint.torque_q32: -0.984494
  constraint.torque_q41: -0.980772
  constraint.torque_q42: -0.970996
  constraint.normal_force: 5.62191e-06
  constraint.friction+: -0.0794867
  constraint.friction-: -0.113532
  constraint.torso: -0.842917
  constraint.clearance: -1.34228e-07
  constraint.corner_previous_front: -0.0633438
  constraint.corner_current_front: -3.73933
  constraint.clearance_mid: -3.5235
  constraint.swing_descent: -5.89141
  constraint.impact_friction+: -0.671719
  constraint.impact_friction-: -0.311971
  constraint.liftoff: -0.324303
  constraint.speed_min: -1.33579
