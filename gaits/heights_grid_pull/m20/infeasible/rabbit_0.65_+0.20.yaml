format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.63477915044920552
  theta_minus: 0.29779096463171861
bezier:
  degree: 5
  coefficients:
    q31: [-1.5008708433868017, -2.5885212599798555, -0.30793997189659333, -0.15795666453938462, 0.22314618416030618, -0.10560926174899465]
    q32: [-0.10560926174899465, -0.82673402870685009, 1.2971172175854815, -1.494950208412998, -1.5, -1.5008708433868017]
    q41: [1.0074882828229432, 1.7876165562464537, 0, 7.5342942354767089e-11, 0, 0.082105349709177253]
    q42: [0.082105349709177253, 0.25957489530946987, 1.8, 1.7999999998692962, 1.4474839274821492, 1.0074882828229432]
properties:
  dtheta_plus: 0
  step_length: 0.64999999999999991
  step_height: 0.20000000000000001
  step_duration: 932570.11508091982
  speed: 6.9699853071487169e-07
  max_abs_torque: 85.820182698724281
  min_normal_force_mg: 0.90369161326389402
  max_friction_ratio: 0.42369074968232695
  swing_clearance_mid: 0.24152634496002534
  cost_of_transport: 0.62633001131887323
  torque_cost: 3729749655.9142208
  zero_dynamics_eigenvalue: 0.3430431060483195
  impact_friction_ratio: 0.18839333642224468
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.65012e+08
  max_constraint_violation: 14.3299
  feasible: false
  evaluations: 1341
  seconds: 0.236625
  nlopt_status: "stopped: nlopt roundoff-limited"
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
  constraint.periodicity: -0.685425
  constraint.eigenvalue: -0.556957
  constraint.phase_velocity: 14.3299
  constraint.torque_q31: 0.192691
  constraint.torque_q32: -0.856488
  constraint.torque_q41: 0.0188226
  constraint.torque_q42: -0.977838
  constraint.normal_force: -0.580975
  constraint.friction+: -0.347479
  constraint.friction-: 0.0867843
  constraint.torso: 0.0952062
  constraint.contact_pull: 0.201266
  constraint.reach: -0.4
  constraint.clearance: 0.210592
  constraint.corner_current_back: -3.94936
  constraint.corner_target_near: -0.502905
  constraint.clearance_mid: -3.83053
  constraint.swing_descent: -10.7255
  constraint.touchdown_forward: 2.65835
  constraint.impact_friction+: -0.676493
  constraint.impact_friction-: -0.30622
  constraint.liftoff: -0.0592062
  constraint.speed_min: 0.999994
