format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36864552778037052
  theta_minus: 0.14529287981888661
bezier:
  degree: 5
  coefficients:
    q31: [-1.2399823149396465, -2.2304080459042295, -0.14500366458232911, -1.4999999999762912, 0.29484314551038848, -0.38136910379919309]
    q32: [-0.38136910379919309, -1.5173080653259916, 1.4999999999990534, -1.5, -1.5, -1.2399823149396465]
    q41: [1.2000012, 1.6198577581102926, 0, 1.3897026148210156, 0, 0.51065159291760709]
    q42: [0.51065159291760709, 1.2830388590815278, 1.7999999999976624, 1.7999999999978928, 1.7999999999984699, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999992
  step_height: 0.14999999999999999
  step_duration: 513938.40759925952
  speed: 6.8101545793189747e-07
  max_abs_torque: 73.027985611366518
  min_normal_force_mg: 1.0329531008534198
  max_friction_ratio: 0.19267048847277657
  swing_clearance_mid: 0.32578468287607765
  cost_of_transport: 0.92831228314045222
  torque_cost: 4247838499.4338589
  zero_dynamics_eigenvalue: 0.43549225754029514
  impact_friction_ratio: 0.32274951763416532
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18631.5
  max_constraint_violation: 0.581955
  feasible: false
  evaluations: 1402
  seconds: 0.359183
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -0.581955
  constraint.eigenvalue: -0.464508
  constraint.phase_velocity: -2.06047
  constraint.torque_q31: -0.512925
  constraint.torque_q32: -0.823279
  constraint.torque_q41: -0.267916
  constraint.torque_q42: -0.978081
  constraint.normal_force: -0.558931
  constraint.friction+: -0.095143
  constraint.friction-: -0.297858
  constraint.torso: -0.00874445
  constraint.contact_pull: -0.0617717
  constraint.reach: -0.000854875
  constraint.clearance: 0.0804468
  constraint.corner_current_back: -4.32169
  constraint.corner_target_near: -1.61107
  constraint.clearance_mid: -5.51569
  constraint.swing_descent: -28.5812
  constraint.touchdown_forward: -17.2998
  constraint.impact_friction+: -0.168682
  constraint.impact_friction-: -0.782979
  constraint.liftoff: -0.172332
  constraint.speed_min: -0.258116
