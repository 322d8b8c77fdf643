format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27182922776262525
  theta_minus: 0.55548198090603629
bezier:
  degree: 5
  coefficients:
    q31: [-0.12770191825932778, -0.21993648363587945, -0.07059359003430557, 0.47350830299141494, 0.23326202107075511, 0.28089240638248514]
    q32: [0.28089240638248514, 0.060791848081433342, -0.72108489935241304, -0.64847255679909055, -0.19272924518470391, -0.12770191825932778]
    q41: [0.0026943875890749146, -0.073714570040228342, 4.2249341664554458e-18, 0.24843861005254109, 0.70893485808915524, 0.8401281556427721]
    q42: [0.8401281556427721, 0.92527903137674672, 1.8, 1.4853092978839266, 0, 0.0026943875890749146]
properties:
  dtheta_plus: 0.73599273659599795
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 1.5497951387306546
  speed: 0.38714794298001515
  max_abs_torque: 85.581353692251213
  min_normal_force_mg: 1.1734790570279217
  max_friction_ratio: 0.4999994096829401
  swing_clearance_mid: 0.12835230825342969
  cost_of_transport: 0.30686722625560481
  torque_cost: 3313.6067638673535
  zero_dynamics_eigenvalue: 0.42935757628235793
  impact_friction_ratio: 0.26297125607001576
  liftoff_velocity: 0.41358971131383226
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3313.59
  max_constraint_violation: 8.22983e-06
  feasible: true
  evaluations: 1513
  seconds: 0.295705
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -8.22983e-06
  constraint.eigenvalue: -0.470642
  constraint.phase_velocity: -0.000205632
  constraint.torque_q31: -0.844294
  constraint.torque_q32: -0.98728
  constraint.torque_q41: -0.675049
  constraint.torque_q42: -0.980754
  constraint.normal_force: -0.974657
  constraint.friction+: -3.36349e-07
  constraint.friction-: -0.479251
  constraint.torso: -0.66957
  constraint.contact_pull: 6.16965e-06
  constraint.reach: -0.4
  constraint.clearance: -5.30149e-07
  constraint.corner_previous_front: -1.16808e-06
  constraint.corner_current_front: -2.42573
  constraint.clearance_mid: -1.56705
  constraint.swing_descent: -5.49065
  constraint.touchdown_forward: -2.69796e-06
  constraint.impact_friction+: -0.737884
  constraint.impact_friction-: -0.229235
  constraint.liftoff: -0.221938
  constraint.speed_min: -0.290616
