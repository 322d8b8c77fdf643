format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18194899043134674
  theta_minus: 0.20957766947053463
bezier:
  degree: 5
  coefficients:
    q31: [-0.25860275507414326, -0.10741563912966998, -0.11923016803726492, 0.28213965824200427, -0.14827680808970453, -0.12713608590975947]
    q32: [-0.12713608590975947, -0.12500164583964576, -0.42031763293237351, -0.8810103277421707, -0.53410507742352553, -0.25860275507414326]
    q41: [0.19446816127981176, 0.05634051503115714, 0, 0, 0.55007383172235136, 0.71458814275480709]
    q42: [0.71458814275480709, 0.85127922024162173, 0.94879961798213974, 1.8, 0.55444575746133873, 0.19446816127981176]
properties:
  dtheta_plus: 0.67170256007385409
  step_length: 0.30000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.99997990009409488
  speed: 0.30000603009297588
  max_abs_torque: 43.947680879662343
  min_normal_force_mg: 0.89560471529872587
  max_friction_ratio: 0.35367579789635489
  swing_clearance_mid: 0.11794155723907918
  cost_of_transport: 0.3186456650711173
  torque_cost: 1286.6894145838794
  zero_dynamics_eigenvalue: 0.58660046342204764
  impact_friction_ratio: 0.092317389807536107
  liftoff_velocity: 0.39163272144720368
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1286.69
  max_constraint_violation: 4.26051e-06
  feasible: true
  evaluations: 748
  seconds: 0.181556
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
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
  constraint.periodicity: 3.70154e-06
  constraint.eigenvalue: -0.3134
  constraint.phase_velocity: -0.549712
  constraint.torque_q31: -0.914161
  constraint.torque_q32: -0.987389
  constraint.torque_q41: -0.928375
  constraint.torque_q42: -0.990734
  constraint.normal_force: -0.695666
  constraint.friction+: -0.161087
  constraint.friction-: -0.392755
  constraint.torso: -0.896335
  constraint.contact_pull: 4.26051e-06
  constraint.reach: -0.4
  constraint.clearance: -2.54736e-07
  constraint.corner_previous_front: 3.06405e-08
  constraint.corner_current_front: -1.95354
  constraint.clearance_mid: -1.35883
  constraint.swing_descent: -6.48545
  constraint.touchdown_forward: 3.76227e-06
  constraint.impact_friction+: -0.589809
  constraint.impact_friction-: -0.405956
  constraint.liftoff: -0.375522
  constraint.speed_min: -1.60696e-06
