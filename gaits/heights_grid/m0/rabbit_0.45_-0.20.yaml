format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10183988462077392
  theta_minus: 0.55636062762431671
bezier:
  degree: 5
  coefficients:
    q31: [-0.0041164245816754652, 0.21372397601388191, 0.18339838815139536, 0.38791168972727919, 0.24469334244266691, 0.22611865185230404]
    q32: [0.22611865185230404, 0.13840534640764601, -0.3960889740613267, -0.2680219410442824, -0.24795753216471428, -0.0041164245816754652]
    q41: [0.16194553531043093, -0.1149841042586322, 0, 0.33633280058530213, 0.75603397267734418, 1.0178764069326531]
    q42: [1.0178764069326531, 1.2915489598082204, 1.8, 1.8, 1.121620489979797, 0.16194553531043093]
properties:
  dtheta_plus: 0.82348213244168633
  step_length: 0.44999999999999996
  step_height: -0.20000000000000001
  step_duration: 0.64091962307449513
  speed: 0.70211612158377579
  max_abs_torque: 30.585650959928998
  min_normal_force_mg: 0.19917268112451852
  max_friction_ratio: 0.27070348817829304
  swing_clearance_mid: 0.24464619401778501
  cost_of_transport: 0.2776718180307266
  torque_cost: 227.75933098951595
  zero_dynamics_eigenvalue: 0.23568527847671494
  impact_friction_ratio: 0.20408233061590778
  liftoff_velocity: 0.63984630066358217
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 227.759
  max_constraint_violation: 2.46823e-06
  feasible: true
  evaluations: 648
  seconds: 0.209018
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: 8.13772e-07
  constraint.eigenvalue: -0.664315
  constraint.phase_velocity: -10.0476
  constraint.torque_q31: -0.994959
  constraint.torque_q32: -0.995468
  constraint.torque_q41: -0.991193
  constraint.torque_q42: -0.958423
  constraint.normal_force: 2.46823e-06
  constraint.friction+: -0.0854985
  constraint.friction-: -0.0972114
  constraint.torso: -0.674159
  constraint.clearance: 3.10746e-07
  constraint.corner_previous_front: -0.0814912
  constraint.corner_current_front: -3.51061
  constraint.clearance_mid: -3.89292
  constraint.swing_descent: -6.99334
  constraint.impact_friction+: -0.689863
  constraint.impact_friction-: -0.289941
  constraint.liftoff: -0.260059
  constraint.speed_min: -1.34039
