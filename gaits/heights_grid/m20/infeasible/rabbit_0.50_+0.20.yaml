format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59723962332059921
  theta_minus: 0.12092860820931614
bezier:
  degree: 5
  coefficients:
    q31: [-1.3726704242271095, -2.3218283708942913, -0.59980560590943288, 0.34895583030942745, 0.23679338821307727, -0.23982331983073332]
    q32: [-0.23982331983073332, -1.1120089951091319, 1.3799383570186929, -1.4999999913580901, -1.4999999977908851, -1.3726704242271095]
    q41: [0.91541028238556588, 1.2288870806688572, 0, 0, 0, 0.08605253665264434]
    q42: [0.08605253665264434, 0.24944751598986717, 1.7999999999813754, 1.7999999999906371, 1.7999999999701961, 0.91541028238556588]
properties:
  dtheta_plus: 0
  step_length: 0.50000000000000011
  step_height: 0.20000000000000001
  step_duration: 718168.23152991361
  speed: 6.962157027398027e-07
  max_abs_torque: 125.71111782578079
  min_normal_force_mg: 0.54096011408698874
  max_friction_ratio: 1.0360525303019474
  swing_clearance_mid: 0.21613099876943281
  cost_of_transport: 1.3874573212666341
  torque_cost: 8926082704.6298981
  zero_dynamics_eigenvalue: 0.45718592309831219
  impact_friction_ratio: 0.184073025190684
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.97145e+09
  max_constraint_violation: 162.012
  feasible: false
  evaluations: 890
  seconds: 0.171526
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -1.03624
  constraint.eigenvalue: -0.442814
  constraint.phase_velocity: 162.012
  constraint.torque_q31: -0.307839
  constraint.torque_q32: -0.651937
  constraint.torque_q41: -0.667764
  constraint.torque_q42: -0.979976
  constraint.normal_force: -0.351854
  constraint.friction+: -0.530961
  constraint.friction-: 0.329473
  constraint.torso: 0.101094
  constraint.reach: -0.4
  constraint.clearance: 0.234333
  constraint.corner_current_back: -4.48386
  constraint.corner_target_near: -1.03977
  constraint.clearance_mid: -3.32262
  constraint.swing_descent: -16.4368
  constraint.impact_friction+: -0.67277
  constraint.impact_friction-: -0.310707
  constraint.liftoff: -0.143629
  constraint.speed_min: 0.999997
