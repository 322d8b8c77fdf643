format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51895744456766579
  theta_minus: 0.4194255837868891
bezier:
  degree: 5
  coefficients:
    q31: [-1.4019193996167221, -2.2167449200527845, -0.77098265602600879, 0.88885943445526461, 0.20870005306240991, -0.0052369534363044257]
    q32: [-0.0052369534363044257, -0.34429971097661366, 1.5, -1.5, -1.5, -1.4019193996167221]
    q41: [1.2000012, 1.6375618561317196, 0, 0.79450827128682366, 0.71438446051917881, 0.28340236434827459]
    q42: [0.28340236434827459, -0.21827200446205453, 1.8, 1.8, 1.689673014479, 1.2000012]
properties:
  dtheta_plus: 0.77828557237004137
  step_length: 0.65000000000000002
  step_height: 0.14999999999999999
  step_duration: 206445.56001984223
  speed: 3.1485298106557784e-06
  max_abs_torque: 148.02952032604495
  min_normal_force_mg: 0.9728653668202013
  max_friction_ratio: 0.49624390961746528
  swing_clearance_mid: 0.17295232460533602
  cost_of_transport: 1.0319468869277564
  torque_cost: 1976323535.399858
  zero_dynamics_eigenvalue: 0.43063766133055387
  impact_friction_ratio: 0.11236889846419887
  liftoff_velocity: 0.050898425745607587
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 21524.8
  max_constraint_violation: 0.288369
  feasible: false
  evaluations: 1603
  seconds: 0.425891
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.0154899
  constraint.eigenvalue: -0.469362
  constraint.phase_velocity: 0.00251828
  constraint.torque_q31: 0.0561697
  constraint.torque_q32: -0.683487
  constraint.torque_q41: 4.5168e-06
  constraint.torque_q42: -0.956467
  constraint.normal_force: -0.461557
  constraint.friction+: -0.0458295
  constraint.friction-: 0.0176012
  constraint.torso: 0.00266895
  constraint.contact_pull: 0.288369
  constraint.reach: 3.84812e-07
  constraint.clearance: 0.000375727
  constraint.corner_current_back: -3.11312
  constraint.corner_target_near: -3.34593
  constraint.clearance_mid: -2.45905
  constraint.swing_descent: -14.3646
  constraint.touchdown_forward: -3.68438
  constraint.impact_friction+: -0.385207
  constraint.impact_friction-: -0.608539
  constraint.liftoff: -0.054957
  constraint.speed_min: -0.305374
