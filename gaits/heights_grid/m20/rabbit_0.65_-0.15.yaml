format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2055810011580001
  theta_minus: 0.65671591691855158
bezier:
  degree: 5
  coefficients:
    q31: [-0.2145343003512161, 0.012850510762650841, 0.097192539966979921, 0.16687307520811154, 0.44929813434417287, 0.63119353216558283]
    q32: [0.63119353216558283, 0.47013174125993362, -0.16368950749905928, -0.8723616209397177, -0.67554609257091203, -0.2145343003512161]
    q41: [0.11996496405810653, -0.047775303379810952, 1.4088434313884761e-17, 0, 0.0020896281871394828, 0.15310313517761195]
    q42: [0.15310313517761195, 0.65610560450367839, 1.8, 1.8, 1.3542378230445868, 0.11996496405810653]
properties:
  dtheta_plus: 1.2340204093357985
  step_length: 0.65000000000000002
  step_height: -0.14999999999999999
  step_duration: 0.67052104858229322
  speed: 0.96939537002502518
  max_abs_torque: 35.874151999764834
  min_normal_force_mg: 0.19999953917175184
  max_friction_ratio: 0.50004951148107235
  swing_clearance_mid: 0.23692136392846128
  cost_of_transport: 0.19160604358488029
  torque_cost: 124.03246042532889
  zero_dynamics_eigenvalue: 0.31940607715139779
  impact_friction_ratio: 0.28792234271290434
  liftoff_velocity: 0.73254347145394716
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 124.032
  max_constraint_violation: 9.95268e-06
  feasible: true
  evaluations: 647
  seconds: 0.114277
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 6.41144e-07
  constraint.eigenvalue: -0.580594
  constraint.phase_velocity: -19.213
  constraint.torque_q31: -0.992481
  constraint.torque_q32: -0.993492
  constraint.torque_q41: -0.999668
  constraint.torque_q42: -0.942802
  constraint.normal_force: 2.28134e-07
  constraint.friction+: 9.95268e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.896
  constraint.clearance: 8.4325e-07
  constraint.corner_previous_front: -0.150658
  constraint.corner_current_front: -3.7269
  constraint.clearance_mid: -3.73843
  constraint.swing_descent: -3.48333
  constraint.impact_friction+: -0.757163
  constraint.impact_friction-: -0.203798
  constraint.liftoff: -0.267481
  constraint.speed_min: -2.23132
