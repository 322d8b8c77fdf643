format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.61036491760298228
  theta_minus: 0.3512523375761909
bezier:
  degree: 5
  coefficients:
    q31: [-1.435233532691778, -3.1300030282882121, -0.17882673959394532, -0.65526232571493359, 0.6226450175773327, -0.037824854815249831]
    q32: [-0.037824854815249831, -1.465720191095842, 1.4999999999941815, -1.5, -1.5, -1.435233532691778]
    q41: [1.2000012, 2.1388901738743931, 0, 1.7999999999968912, 0, 0.32841835460528973]
    q42: [0.32841835460528973, 0.9756698624594764, 1.8, 1.8, 1.5631040000954384, 1.2000012]
properties:
  dtheta_plus: 0.2607647750037887
  step_length: 0.65000000000000024
  step_height: 0.20000000000000001
  step_duration: 876674.77982461581
  speed: 7.4143800524298963e-07
  max_abs_torque: 90.548314441271486
  min_normal_force_mg: 0.62405182786467794
  max_friction_ratio: 0.70817347306050982
  swing_clearance_mid: 0.1791174132224411
  cost_of_transport: 1.0848749941757905
  torque_cost: 8918592478.896719
  zero_dynamics_eigenvalue: 0.30237139072866631
  impact_friction_ratio: 0.091923090486195902
  liftoff_velocity: 0.032346282689354855
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 29408.9
  max_constraint_violation: 2.005
  feasible: false
  evaluations: 1549
  seconds: 0.44521
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.564509
  constraint.eigenvalue: -0.597629
  constraint.phase_velocity: 0.346146
  constraint.torque_q31: 1.70916
  constraint.torque_q32: -0.167877
  constraint.torque_q41: -0.210462
  constraint.torque_q42: -0.965669
  constraint.normal_force: 0.632383
  constraint.friction+: 0.447653
  constraint.friction-: 0.502773
  constraint.torso: 0.219743
  constraint.contact_pull: 2.005
  constraint.reach: -0.103649
  constraint.clearance: 0.117477
  constraint.corner_current_back: -3.15209
  constraint.corner_target_near: -2.37855
  constraint.clearance_mid: -2.58235
  constraint.swing_descent: -17.5097
  constraint.touchdown_forward: -6.61565
  constraint.impact_friction+: -0.406364
  constraint.impact_friction-: -0.589438
  constraint.liftoff: -0.0645268
  constraint.speed_min: -0.242575
