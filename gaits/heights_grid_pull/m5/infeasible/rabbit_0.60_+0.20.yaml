format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.60371891481134776
  theta_minus: 0.25934214874199252
bezier:
  degree: 5
  coefficients:
    q31: [-1.4772216065256898, -2.5568639066589869, 0.014907685165803637, -0.33125946301450232, 0.37044105729212318, -0.13369274639773956]
    q32: [-0.13369274639773956, -1.0043860549963581, 1.4630012616158721, -1.4999999995894637, -1.5, -1.4772216065256898]
    q41: [1.0325190870701819, 1.5446321092991921, 1.6139177357801954e-09, 0.33830344728113726, 5.1571310757383144e-09, 0.071583493920962013]
    q42: [0.071583493920962013, 0.21336808121922307, 1.7999999996930676, 1.7999999991750344, 1.2629306511448619, 1.0325190870701819]
properties:
  dtheta_plus: 0
  step_length: 0.59999999999999998
  step_height: 0.20000000000000001
  step_duration: 863061.06355334097
  speed: 6.9519994046506696e-07
  max_abs_torque: 54.70966866561254
  min_normal_force_mg: 0.57579994397110768
  max_friction_ratio: 0.504465107467578
  swing_clearance_mid: 0.20098845229366938
  cost_of_transport: 0.66860264101072808
  torque_cost: 2877859760.3392186
  zero_dynamics_eigenvalue: 0.36782507697646449
  impact_friction_ratio: 0.083529762521644013
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.21541e+09
  max_constraint_violation: 17.9336
  feasible: false
  evaluations: 1322
  seconds: 0.309273
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.692854
  constraint.eigenvalue: -0.532175
  constraint.phase_velocity: 17.9336
  constraint.torque_q31: -0.366493
  constraint.torque_q32: -0.85647
  constraint.torque_q41: -0.571285
  constraint.torque_q42: -0.977234
  constraint.normal_force: -0.323589
  constraint.friction+: -0.251818
  constraint.friction-: 0.0407931
  constraint.torso: 0.0824343
  constraint.contact_pull: 0.351049
  constraint.reach: -0.0385686
  constraint.clearance: 0.199586
  constraint.corner_current_back: -3.57318
  constraint.corner_target_near: -1.79219
  constraint.clearance_mid: -3.01977
  constraint.swing_descent: -15.8289
  constraint.touchdown_forward: -8.9923
  constraint.impact_friction+: -0.415025
  constraint.impact_friction-: -0.581505
  constraint.liftoff: -0.11001
  constraint.speed_min: 0.999995
