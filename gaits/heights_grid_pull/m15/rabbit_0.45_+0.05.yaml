format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33373902443303122
  theta_minus: 0.25151621937201668
bezier:
  degree: 5
  coefficients:
    q31: [-0.89195348184506629, -1.0162772447193646, -0.50884468420239382, 0.50814202392509611, -0.083958482382253813, -0.057546312844178854]
    q32: [-0.057546312844178854, -0.2807892835073954, -0.23258172291284357, -1.430752433821358, -1.4999999999999996, -0.89195348184506629]
    q41: [0.58124599911254393, 0.60516681696536623, 2.9447061707202858e-16, 7.3979001190295228e-20, 4.4538463750946565e-16, 0.082942148720864736]
    q42: [0.082942148720864736, 0.26922467076220274, 1.7999999999999992, 1.7999999999999994, 1.5462825875240538, 0.58124599911254393]
properties:
  dtheta_plus: 0.68004563906962923
  step_length: 0.45000000000000012
  step_height: 0.050000000000000003
  step_duration: 1.3016538850747605
  speed: 0.34571402210669416
  max_abs_torque: 58.74823669680088
  min_normal_force_mg: 1.0232011715918496
  max_friction_ratio: 0.37043347077980798
  swing_clearance_mid: 0.19380145813444127
  cost_of_transport: 0.36010187433521035
  torque_cost: 2503.0749478010539
  zero_dynamics_eigenvalue: 0.5666066961714471
  impact_friction_ratio: 0.068125542019554911
  liftoff_velocity: 0.28785262296554637
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2503.07
  max_constraint_violation: 2.53972e-06
  feasible: true
  evaluations: 1839
  seconds: 0.337094
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -2.53972e-06
  constraint.eigenvalue: -0.333393
  constraint.phase_velocity: -0.896704
  constraint.torque_q31: -0.849191
  constraint.torque_q32: -0.955358
  constraint.torque_q41: -0.892758
  constraint.torque_q42: -0.988775
  constraint.normal_force: -0.8232
  constraint.friction+: -0.132572
  constraint.friction-: -0.387482
  constraint.torso: -0.402663
  constraint.contact_pull: -0.419363
  constraint.reach: -0.353492
  constraint.clearance: 1.13943e-09
  constraint.corner_current_back: -3.48448
  constraint.corner_target_near: -2.47214
  constraint.clearance_mid: -2.87603
  constraint.swing_descent: -13.7788
  constraint.touchdown_forward: 1.15919e-08
  constraint.impact_friction+: -0.566812
  constraint.impact_friction-: -0.430876
  constraint.liftoff: -0.275073
  constraint.speed_min: -0.152412
