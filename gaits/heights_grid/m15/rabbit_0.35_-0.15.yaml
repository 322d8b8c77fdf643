format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.092739569346171863
  theta_minus: 0.40424072622451024
bezier:
  degree: 5
  coefficients:
    q31: [-0.051537513197725426, 0.15616313234894402, -0.080314934658835713, 0.18716182298927478, 0.057288390379325184, 0.0022665476391742767]
    q32: [0.0022665476391742767, -0.12882100108076833, -0.88828651528500691, -0.52393099201644167, -0.3096439774415492, -0.051537513197725426]
    q41: [0.11497443760373122, -0.13422155488423218, 4.6722138847200194e-17, 0.23568636592500414, 0.68668553707407154, 1.001326907071296]
    q42: [1.001326907071296, 1.3874022604095828, 1.8, 1.8, 0.96236772978716389, 0.11497443760373122]
properties:
  dtheta_plus: 0.66190188082007217
  step_length: 0.34999999999999998
  step_height: -0.14999999999999999
  step_duration: 0.63962309062484957
  speed: 0.54719725589969559
  max_abs_torque: 16.263223930456409
  min_normal_force_mg: 0.19944173485961172
  max_friction_ratio: 0.22709541299459068
  swing_clearance_mid: 0.22593813132633858
  cost_of_transport: 0.31843364909937694
  torque_cost: 227.82573578282017
  zero_dynamics_eigenvalue: 0.2727769209018458
  impact_friction_ratio: 0.14478906143720097
  liftoff_velocity: 0.68460461443394083
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 227.826
  max_constraint_violation: 2.51688e-06
  feasible: true
  evaluations: 884
  seconds: 0.14335
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 2.96435e-07
  constraint.eigenvalue: -0.627223
  constraint.phase_velocity: -4.43661
  constraint.torque_q31: -0.996657
  constraint.torque_q32: -0.991192
  constraint.torque_q41: -0.99243
  constraint.torque_q42: -0.988245
  constraint.normal_force: 2.51688e-06
  constraint.friction+: -0.0902324
  constraint.friction-: -0.0914743
  constraint.torso: -0.835518
  constraint.reach: -0.4
  constraint.clearance: -1.36861e-09
  constraint.corner_previous_front: -0.129469
  constraint.corner_current_front: -3.46971
  constraint.clearance_mid: -3.51876
  constraint.swing_descent: -8.04553
  constraint.impact_friction+: -0.638135
  constraint.impact_friction-: -0.351545
  constraint.liftoff: -0.366459
  constraint.speed_min: -0.82399
