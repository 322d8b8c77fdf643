format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17469731070467637
  theta_minus: 0.62738887347348615
bezier:
  degree: 5
  coefficients:
    q31: [-0.17537444286466236, 0.058603096875043031, 0.13772780442352153, 0.24511426319720964, 0.38575997832620051, 0.50365883033288894]
    q32: [0.50365883033288894, 0.39755056634047148, -0.15816881155023507, -0.74287761212496106, -0.54826494001785842, -0.17537444286466236]
    q41: [0.1320848661337311, -0.036963877588296667, 0, 3.8397485806695129e-16, 0.18837167561106691, 0.3781906880949536]
    q42: [0.3781906880949536, 0.78576370280880725, 1.8, 1.8, 1.2391867132861187, 0.1320848661337311]
properties:
  dtheta_plus: 1.2443290439767736
  step_length: 0.59999999999999998
  step_height: -0.14999999999999999
  step_duration: 0.6145185990960168
  speed: 0.97637402819479457
  max_abs_torque: 33.304599872992618
  min_normal_force_mg: 0.19820582077008841
  max_friction_ratio: 0.48203770156823789
  swing_clearance_mid: 0.23970259896907681
  cost_of_transport: 0.17665082634080478
  torque_cost: 106.90843907412804
  zero_dynamics_eigenvalue: 0.32295157901807608
  impact_friction_ratio: 0.27939924045629833
  liftoff_velocity: 0.78787877189336941
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.908
  max_constraint_violation: 6.95767e-06
  feasible: true
  evaluations: 511
  seconds: 0.121815
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -6.63118e-06
  constraint.eigenvalue: -0.577048
  constraint.phase_velocity: -21.2186
  constraint.torque_q31: -0.996526
  constraint.torque_q32: -0.993977
  constraint.torque_q41: -0.998913
  constraint.torque_q42: -0.950702
  constraint.normal_force: 6.95767e-06
  constraint.friction+: -0.00427326
  constraint.friction-: -0.166302
  constraint.torso: -0.891058
  constraint.clearance: -3.43531e-07
  constraint.corner_previous_front: -0.138163
  constraint.corner_current_front: -3.6432
  constraint.clearance_mid: -3.79405
  constraint.swing_descent: -4.11123
  constraint.impact_friction+: -0.75065
  constraint.impact_friction-: -0.212464
  constraint.liftoff: -0.297465
  constraint.speed_min: -2.2546
