format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13310824647490982
  theta_minus: 0.46158507702545076
bezier:
  degree: 5
  coefficients:
    q31: [0.20037530928551855, -0.48135476577112296, 0.43265909532661934, 0.48022379744933363, 0.66506355414980867, 0.26158507702545092]
    q32: [0.26158507702545092, -1.0826440338178023, 1.5, -0.17637581138964237, 0.2163157742561044, 0.20037530928551855]
    q41: [0.1330328884791433, -0.74118743355517891, 0.3151166560358018, 0.64372130276932515, 0.85400252675472221, 1.2]
    q42: [1.2, 1.6025770128096526, 0.9849803949002921, 1.8, 0.70512196422301832, 0.1330328884791433]
properties:
  dtheta_plus: 0.25118255924760841
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 1.3333204783782238
  speed: 0.30000289239278588
  max_abs_torque: 110.88153622785651
  min_normal_force_mg: 0.80668904035026057
  max_friction_ratio: 0.23971773912722544
  swing_clearance_mid: 0.24022401206576097
  cost_of_transport: 0.84862295225254791
  torque_cost: 8858.3070255570456
  zero_dynamics_eigenvalue: 0.47129034587491475
  impact_friction_ratio: 0.070976637762660916
  liftoff_velocity: 0.30608345437089546
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8858.29
  max_constraint_violation: 1.29981e-06
  feasible: true
  evaluations: 3213
  seconds: 0.784075
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: 5.47661e-07
  constraint.eigenvalue: -0.42871
  constraint.phase_velocity: -0.315936
  constraint.torque_q31: -0.457699
  constraint.torque_q32: -0.867918
  constraint.torque_q41: -0.580058
  constraint.torque_q42: -0.980668
  constraint.normal_force: -0.60713
  constraint.friction+: -0.263899
  constraint.friction-: -0.225735
  constraint.torso: -0.0396526
  constraint.contact_pull: 1.29981e-06
  constraint.reach: -0.4
  constraint.clearance: -3.05147e-08
  constraint.corner_previous_front: -2.38313
  constraint.corner_current_front: -0.922574
  constraint.clearance_mid: -3.80448
  constraint.swing_descent: -9.51329
  constraint.touchdown_forward: 2.44249e-12
  constraint.impact_friction+: -0.569544
  constraint.impact_friction-: -0.427947
  constraint.liftoff: -0.298925
  constraint.speed_min: -3.25049e-06
