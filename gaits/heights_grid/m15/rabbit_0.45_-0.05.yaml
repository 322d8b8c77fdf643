format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18893248117759931
  theta_minus: 0.38839352736074151
bezier:
  degree: 5
  coefficients:
    q31: [-0.20857248475361848, 0.028909094550876258, 0.087972028480689746, 0.061379974434898482, 0.26275104281711242, 0.30730086436989612]
    q32: [0.30730086436989612, 0.20403934419307301, -0.25550378992555134, -0.88931037315090866, -0.5727814502779397, -0.20857248475361848]
    q41: [0.14891408973276471, -0.057131324350864543, 2.1407063675957932e-17, 2.1358306341931607e-17, 0.010068099886110083, 0.27181940856241715]
    q42: [0.27181940856241715, 0.70065146879897, 1.8, 1.8, 1.0925374107417103, 0.14891408973276471]
properties:
  dtheta_plus: 1.0817531622212313
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 0.63884403119389876
  speed: 0.70439728326023654
  max_abs_torque: 15.443132381999954
  min_normal_force_mg: 0.30255334265968592
  max_friction_ratio: 0.50002643820868709
  swing_clearance_mid: 0.21572508503367926
  cost_of_transport: 0.14086000030366341
  torque_cost: 71.206573668033414
  zero_dynamics_eigenvalue: 0.4981156964037961
  impact_friction_ratio: 0.29670259365057694
  liftoff_velocity: 0.67919153615810268
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 71.2066
  max_constraint_violation: 7.93738e-06
  feasible: true
  evaluations: 886
  seconds: 0.14279
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 4.68383e-07
  constraint.eigenvalue: -0.401884
  constraint.phase_velocity: -9.81093
  constraint.torque_q31: -0.997099
  constraint.torque_q32: -0.997949
  constraint.torque_q41: -0.999236
  constraint.torque_q42: -0.9894
  constraint.normal_force: -0.102554
  constraint.friction+: 7.93738e-06
  constraint.friction-: -0.302562
  constraint.torso: -0.90141
  constraint.reach: -0.4
  constraint.clearance: 8.31396e-07
  constraint.corner_previous_front: -0.486968
  constraint.corner_current_front: -3.16277
  constraint.clearance_mid: -3.3145
  constraint.swing_descent: -3.35285
  constraint.impact_friction+: -0.763792
  constraint.impact_friction-: -0.1949
  constraint.liftoff: -0.381996
  constraint.speed_min: -1.34799
