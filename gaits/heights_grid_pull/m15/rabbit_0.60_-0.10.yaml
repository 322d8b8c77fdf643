format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28462145658325794
  theta_minus: 0.51207146895985023
bezier:
  degree: 5
  coefficients:
    q31: [-0.15688356862684594, -0.092230534588900473, -0.10796109917956452, 0.49767250111627437, 0.2162557457430819, 0.34963864789978094]
    q32: [0.34963864789978094, 0.34167088867243045, -0.26729773187964367, -0.86678299216956001, -0.28907684767843977, -0.15688356862684594]
    q41: [0.0041774337703098319, -0.037564937676214466, 0, 5.2304284492953046e-20, 0.53374525132414896, 0.58451885180327245]
    q42: [0.58451885180327245, 0.59276003875601657, 1.09531748574096, 1.7998011637286511, 0, 0.0041774337703098319]
properties:
  dtheta_plus: 0.95028714377947121
  step_length: 0.6000000000000002
  step_height: -0.10000000000000001
  step_duration: 1.4789991039989303
  speed: 0.40567975895165531
  max_abs_torque: 62.279926798927541
  min_normal_force_mg: 1.0691628380743308
  max_friction_ratio: 0.49999840440140791
  swing_clearance_mid: 0.097492955871092191
  cost_of_transport: 0.21221636572160626
  torque_cost: 1800.8378706857461
  zero_dynamics_eigenvalue: 0.48264484643790811
  impact_friction_ratio: 0.27357816095237603
  liftoff_velocity: 0.46868462372304592
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1800.84
  max_constraint_violation: 7.42625e-06
  feasible: true
  evaluations: 2448
  seconds: 0.605251
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.85448e-07
  constraint.eigenvalue: -0.417355
  constraint.phase_velocity: -0.108629
  constraint.torque_q31: -0.891419
  constraint.torque_q32: -0.981593
  constraint.torque_q41: -0.829292
  constraint.torque_q42: -0.972543
  constraint.normal_force: -0.869163
  constraint.friction+: -2.07446e-06
  constraint.friction-: -0.38972
  constraint.torso: -0.748118
  constraint.contact_pull: 7.42625e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0284295
  constraint.corner_previous_front: -2.4922e-07
  constraint.corner_current_front: -1.56085
  constraint.clearance_mid: -0.949859
  constraint.swing_descent: -4.97469
  constraint.touchdown_forward: -4.19607e-08
  constraint.impact_friction+: -0.746159
  constraint.impact_friction-: -0.218396
  constraint.liftoff: -0.262792
  constraint.speed_min: -0.35227
