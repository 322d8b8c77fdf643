format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33996900919163553
  theta_minus: 0.5008521448548493
bezier:
  degree: 5
  coefficients:
    q31: [-0.60802885286357078, -0.6918562765953824, 0.085549116722109547, -0.027063341703656631, 0.071602309785483806, 0.3045788091915807]
    q32: [0.3045788091915807, 0.064292823614954725, 0.86636167262839647, -0.98863598199009817, -1.0226485239031022, -0.60802885286357078]
    q41: [0.16309878991086532, 0.20897610466269512, 7.8249962458536333e-17, 2.0474697453223682e-16, 0, 0.019525773893531988]
    q42: [0.019525773893531988, 0.30113918473223494, 0.13294771190957064, 1.8, 1.1867817921998365, 0.16309878991086532]
properties:
  dtheta_plus: 0.89799402844842557
  step_length: 0.65000000000000013
  step_height: -0.050000000000000003
  step_duration: 1.1664044684486106
  speed: 0.55726809831630697
  max_abs_torque: 38.000598477439524
  min_normal_force_mg: 0.55308157263858648
  max_friction_ratio: 0.50000002669598276
  swing_clearance_mid: 0.11738209754519702
  cost_of_transport: 0.1502879253033064
  torque_cost: 547.9881332221413
  zero_dynamics_eigenvalue: 0.41574535434122656
  impact_friction_ratio: 0.43680589255590241
  liftoff_velocity: 0.50216506675301043
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 547.986
  max_constraint_violation: 2.60401e-06
  feasible: true
  evaluations: 902
  seconds: 0.144831
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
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
  constraint.periodicity: -2.60401e-06
  constraint.eigenvalue: -0.484255
  constraint.phase_velocity: -2.9505
  constraint.torque_q31: -0.935978
  constraint.torque_q32: -0.983286
  constraint.torque_q41: -0.998086
  constraint.torque_q42: -0.994191
  constraint.normal_force: -0.353081
  constraint.friction+: -4.32292e-08
  constraint.friction-: -0.404876
  constraint.torso: -0.596652
  constraint.reach: -0.4
  constraint.clearance: -4.08911e-08
  constraint.corner_previous_front: -0.640766
  constraint.corner_current_front: -1.56562
  constraint.clearance_mid: -1.34764
  constraint.swing_descent: -1.99892
  constraint.impact_friction+: -0.85848
  constraint.impact_friction-: -0.0579105
  constraint.liftoff: -0.242199
  constraint.speed_min: -0.857579
