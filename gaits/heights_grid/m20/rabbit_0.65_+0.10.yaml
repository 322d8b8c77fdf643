format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50630962953674707
  theta_minus: 0.37912926836086824
bezier:
  degree: 5
  coefficients:
    q31: [-1.3759087819485163, -1.669464302541886, -1.0187717144813371, 0.27147182107426837, -0.71749809310398571, -0.16387488115941029]
    q32: [-0.16387488115941029, 0.38097581672714254, 0.52135157932829224, -1.5, -1.4999999999999996, -1.3759087819485163]
    q41: [0.82960485301085007, 1.2937373691870788, 6.7726848638322533e-17, 4.4866170545757814e-17, 1.2281060527129442, 0.17641484722786885]
    q42: [0.17641484722786885, -1.0362846845114912, 1.8, 1.7999999999999989, 1.1851441291912173, 0.82960485301085007]
properties:
  dtheta_plus: 1.1639765626920715
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.1907351318206516
  speed: 0.54588126496791978
  max_abs_torque: 142.1432180897867
  min_normal_force_mg: 0.20000007922810067
  max_friction_ratio: 0.49999999648028226
  swing_clearance_mid: 0.17870085984242245
  cost_of_transport: 0.67175088629025692
  torque_cost: 8127.3595617930214
  zero_dynamics_eigenvalue: 0.59725374706370626
  impact_friction_ratio: 0.34787071278515325
  liftoff_velocity: 0.065554955227082864
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8127.36
  max_constraint_violation: 1.51259e-06
  feasible: true
  evaluations: 1552
  seconds: 0.281041
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -8.25809e-07
  constraint.eigenvalue: -0.302746
  constraint.phase_velocity: -4.39965
  constraint.torque_q31: -0.564759
  constraint.torque_q32: -0.686514
  constraint.torque_q41: -0.102011
  constraint.torque_q42: -0.875438
  constraint.normal_force: 1.51259e-06
  constraint.friction+: -0.189489
  constraint.friction-: 6.42627e-07
  constraint.torso: -3.98936e-09
  constraint.clearance: 2.76575e-09
  constraint.corner_current_back: -2.66803
  constraint.corner_target_near: 3.5891e-09
  constraint.clearance_mid: -2.57402
  constraint.swing_descent: -4.75317
  constraint.impact_friction+: -0.8008
  constraint.impact_friction-: -0.143684
  constraint.liftoff: -0.0480096
  constraint.speed_min: -0.819617
