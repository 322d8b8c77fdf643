format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18854320325614649
  theta_minus: 0.38889085324276218
bezier:
  degree: 5
  coefficients:
    q31: [-0.207683698822719, 0.026721712094426753, 0.096901849993828504, 0.088718311865238819, 0.27505785017206791, 0.31198121701228021]
    q32: [0.31198121701228021, 0.21271459615009147, -0.23728179699339291, -0.84772347932166336, -0.5512102501148648, -0.207683698822719]
    q41: [0.15694869864233285, -0.048463998507581874, 7.0276591156720827e-19, 2.029474674467292e-18, 0.012937573694956682, 0.27248697997015175]
    q42: [0.27248697997015175, 0.68692930214612935, 1.8, 1.8, 1.078172905730743, 0.15694869864233285]
properties:
  dtheta_plus: 1.0895434780248465
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 0.63330509483557773
  speed: 0.71055799751118631
  max_abs_torque: 13.992773264935094
  min_normal_force_mg: 0.30983637933326874
  max_friction_ratio: 0.50002527312526734
  swing_clearance_mid: 0.21608446021007111
  cost_of_transport: 0.13054560522761408
  torque_cost: 65.742451759575616
  zero_dynamics_eigenvalue: 0.49894590961624052
  impact_friction_ratio: 0.3129490932156041
  liftoff_velocity: 0.67923016870372344
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 65.7425
  max_constraint_violation: 7.77792e-06
  feasible: true
  evaluations: 682
  seconds: 0.163516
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
  constraint.periodicity: 4.93714e-07
  constraint.eigenvalue: -0.401054
  constraint.phase_velocity: -10.2124
  constraint.torque_q31: -0.997238
  constraint.torque_q32: -0.997976
  constraint.torque_q41: -0.999285
  constraint.torque_q42: -0.991298
  constraint.normal_force: -0.109837
  constraint.friction+: 7.77792e-06
  constraint.friction-: -0.309845
  constraint.torso: -0.894716
  constraint.clearance: 8.2589e-07
  constraint.corner_previous_front: -0.505837
  constraint.corner_current_front: -3.11668
  constraint.clearance_mid: -3.32169
  constraint.swing_descent: -3.41369
  constraint.impact_friction+: -0.775844
  constraint.impact_friction-: -0.178514
  constraint.liftoff: -0.386662
  constraint.speed_min: -1.36852
