format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22231270286854246
  theta_minus: 0.40962634581652291
bezier:
  degree: 5
  coefficients:
    q31: [-0.14007913454007781, -0.29547891000254256, -0.10911770853229916, 0.50442695078882926, 0.017546959225103055, -0.030435763333032953]
    q32: [-0.030435763333032953, -0.30509347763803091, -0.92493846599992502, -0.37955259728848062, -0.21294360564540268, -0.14007913454007781]
    q41: [0.031065362062555238, -0.017140025839404577, 0, 0.29329166001363183, 0.86204840039088471, 1.0756567170185962]
    q42: [1.0756567170185962, 1.2415014506891811, 1.7021082424751028, 0.8720794875363993, 0, 0.031065362062555238]
properties:
  dtheta_plus: 0.52231822165425501
  step_length: 0.45000000000000001
  step_height: -0.14999999999999999
  step_duration: 1.4275436201140674
  speed: 0.31522679493607553
  max_abs_torque: 79.624928742421048
  min_normal_force_mg: 1.0809161621392858
  max_friction_ratio: 0.44044132813177661
  swing_clearance_mid: 0.096892936903977545
  cost_of_transport: 0.49361250537136492
  torque_cost: 4290.1110781833813
  zero_dynamics_eigenvalue: 0.45179244278234226
  impact_friction_ratio: 0.16292214895076088
  liftoff_velocity: 0.35123894965531888
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4290.11
  max_constraint_violation: 1.35482e-06
  feasible: true
  evaluations: 2686
  seconds: 0.428215
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: 2.88432e-07
  constraint.eigenvalue: -0.448208
  constraint.phase_velocity: -2.92455e-05
  constraint.torque_q31: -0.903202
  constraint.torque_q32: -0.991569
  constraint.torque_q41: -0.718216
  constraint.torque_q42: -0.989232
  constraint.normal_force: -0.88097
  constraint.friction+: -0.0648915
  constraint.friction-: -0.52413
  constraint.torso: -0.65763
  constraint.contact_pull: 9.01332e-07
  constraint.reach: -1.12078e-05
  constraint.clearance: 1.35482e-06
  constraint.corner_previous_front: -1.18519e-07
  constraint.corner_current_front: -2.14413
  constraint.clearance_mid: -0.937859
  constraint.swing_descent: -7.07448
  constraint.touchdown_forward: -4.7084
  constraint.impact_friction+: -0.654295
  constraint.impact_friction-: -0.332691
  constraint.liftoff: -0.240894
  constraint.speed_min: -0.0507529
