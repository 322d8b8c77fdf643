format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18893368888308554
  theta_minus: 0.38839251117746876
bezier:
  degree: 5
  coefficients:
    q31: [-0.20858564248303185, 0.028889813357361932, 0.087974882398854717, 0.061354087965445669, 0.26273221728546986, 0.30728307813149364]
    q32: [0.30728307813149364, 0.20401647806721668, -0.25550124894739806, -0.88934636082850449, -0.57279359829400167, -0.20858564248303185]
    q41: [0.14891420552823362, -0.057119126330446385, 5.8647502476703688e-18, 0, 0.010074451640202847, 0.27182916442029126]
    q42: [0.27182916442029126, 0.70067145621961635, 1.8, 1.7999999999999998, 1.0925239098791162, 0.14891420552823362]
properties:
  dtheta_plus: 1.0817452659283679
  step_length: 0.44999999999999996
  step_height: -0.050000000000000003
  step_duration: 0.63884644251398004
  speed: 0.7043946245191034
  max_abs_torque: 15.442589483087135
  min_normal_force_mg: 0.30253611482855097
  max_friction_ratio: 0.50002642506649053
  swing_clearance_mid: 0.21572463777868103
  cost_of_transport: 0.14085988161008817
  torque_cost: 71.206583089876119
  zero_dynamics_eigenvalue: 0.49810793350376664
  impact_friction_ratio: 0.29670101834260809
  liftoff_velocity: 0.67919585637040814
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 71.2066
  max_constraint_violation: 7.9332e-06
  feasible: true
  evaluations: 715
  seconds: 0.418281
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 4.66531e-07
  constraint.eigenvalue: -0.401892
  constraint.phase_velocity: -9.81074
  constraint.torque_q31: -0.9971
  constraint.torque_q32: -0.997949
  constraint.torque_q41: -0.999236
  constraint.torque_q42: -0.989401
  constraint.normal_force: -0.102537
  constraint.friction+: 7.9332e-06
  constraint.friction-: -0.302544
  constraint.torso: -0.901429
  constraint.clearance: 8.32108e-07
  constraint.corner_previous_front: -0.48697
  constraint.corner_current_front: -3.16277
  constraint.clearance_mid: -3.31449
  constraint.swing_descent: -3.35289
  constraint.impact_friction+: -0.763791
  constraint.impact_friction-: -0.194901
  constraint.liftoff: -0.381995
  constraint.speed_min: -1.34798
