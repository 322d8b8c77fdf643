format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20475027824430328
  theta_minus: 0.2382683406610776
bezier:
  degree: 5
  coefficients:
    q31: [-0.36122155743175066, -0.11602025361602511, -0.0034189450112819138, 0.027893828215014162, 0.049934022426382084, 0.17233586893554481]
    q32: [0.17233586893554481, 0.20537864787918858, -0.12995588960932425, -0.83791287835241945, -0.80580115252003104, -0.36122155743175066]
    q41: [0.25680098246886679, -0.003335378061956662, 9.7487310502707638e-17, 0, 6.6592152775024036e-17, 0.075723367545037584]
    q42: [0.075723367545037584, 0.21124688459427607, 1.5077047796445557, 1.8, 1.2666918825006708, 0.25680098246886679]
properties:
  dtheta_plus: 0.87149685086365636
  step_length: 0.34999999999999998
  step_duration: 0.87857447815840006
  speed: 0.39837260095882016
  max_abs_torque: 23.215047371294126
  min_normal_force_mg: 1.0478666912248749
  max_friction_ratio: 0.30808739736921992
  swing_clearance_mid: 0.17790801207655793
  cost_of_transport: 0.19160647351277521
  torque_cost: 186.67495020490415
  zero_dynamics_eigenvalue: 0.70909700637383755
  impact_friction_ratio: 0.302691324142704
  liftoff_velocity: 0.4263607246366693
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 186.674
  max_constraint_violation: 3.04733e-06
  feasible: true
  evaluations: 564
  seconds: 0.0954833
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -3.04733e-06
  constraint.eigenvalue: -0.190903
  constraint.phase_velocity: -1.6701
  constraint.torque_q31: -0.989741
  constraint.torque_q32: -0.993106
  constraint.torque_q41: -0.99763
  constraint.torque_q42: -0.976047
  constraint.normal_force: -0.847862
  constraint.friction+: -0.223231
  constraint.friction-: -0.389122
  constraint.torso: -0.906993
  constraint.clearance: -3.6195e-07
  constraint.clearance_mid: -2.55816
  constraint.swing_descent: -4.32472
  constraint.impact_friction+: -0.768267
  constraint.impact_friction-: -0.188847
  constraint.liftoff: -0.354776
  constraint.speed_min: -0.327928
