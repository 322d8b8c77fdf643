format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3280287247323137
  theta_minus: 0.25800266290741258
bezier:
  degree: 5
  coefficients:
    q31: [-0.89493973708266461, -0.95405423811297663, -0.66606021235983204, 0.71537212896974522, -0.067142767194221187, -0.045114230096199748]
    q32: [-0.045114230096199748, -0.23625067418684842, -0.72407161580998702, -1.2299650612066471, -1.4999999999999973, -0.89493973708266461]
    q41: [0.6051446594542691, 0.55871303122624838, 1.384516956181701e-15, 2.590288457689809e-15, 0, 0.077556420760792041]
    q42: [0.077556420760792041, 0.24693513098274888, 1.7999999999999989, 1.8, 1.5752315376562291, 0.6051446594542691]
properties:
  dtheta_plus: 0.75012338260095801
  step_length: 0.45000000000000001
  step_height: 0.050000000000000003
  step_duration: 1.236200673846477
  speed: 0.36401856876506217
  max_abs_torque: 44.962545908129393
  min_normal_force_mg: 0.65622763848497834
  max_friction_ratio: 0.50000006605758085
  swing_clearance_mid: 0.19828562657223242
  cost_of_transport: 0.30239839088310322
  torque_cost: 1543.2007169188319
  zero_dynamics_eigenvalue: 0.52071495234574927
  impact_friction_ratio: 0.052559080986287227
  liftoff_velocity: 0.35585833405941075
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1543.2
  max_constraint_violation: 2.9404e-06
  feasible: true
  evaluations: 910
  seconds: 0.214864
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
  constraint.periodicity: -2.45313e-06
  constraint.eigenvalue: -0.379285
  constraint.phase_velocity: -1.76832
  constraint.torque_q31: -0.910148
  constraint.torque_q32: -0.937827
  constraint.torque_q41: -0.942242
  constraint.torque_q42: -0.990145
  constraint.normal_force: -0.456227
  constraint.friction+: 7.95755e-07
  constraint.friction-: -0.314246
  constraint.torso: -0.395376
  constraint.contact_pull: 2.9404e-06
  constraint.reach: -0.329702
  constraint.clearance: 4.84202e-10
  constraint.corner_current_back: -3.15362
  constraint.corner_target_near: -2.74698
  constraint.clearance_mid: -2.96571
  constraint.swing_descent: -14.1812
  constraint.touchdown_forward: 1.13793e-08
  constraint.impact_friction+: -0.551797
  constraint.impact_friction-: -0.446824
  constraint.liftoff: -0.323709
  constraint.speed_min: -0.213425
