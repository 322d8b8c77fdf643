format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29556608841018156
  theta_minus: 0.59557948131404892
bezier:
  degree: 5
  coefficients:
    q31: [-0.11636658658001589, -0.22397399740375615, 0.0038751831378350961, 0.58374737653861142, 0.34524228787470412, 0.39682260924963308]
    q32: [0.39682260924963308, 0.17261688883049067, -0.514851230921062, -0.71924489363260147, -0.1623612967234957, -0.11636658658001589]
    q41: [0.0016958381174577459, -0.10626783878295898, 0, 0.20498859572313582, 0.68049495885859168, 0.75760858590662072]
    q42: [0.75760858590662072, 0.76050119881263922, 1.7698049833681033, 1.8, 0, 0.0016958381174577459]
properties:
  dtheta_plus: 0.81086285983939632
  step_length: 0.65000000000000013
  step_height: -0.14999999999999999
  step_duration: 1.5640121651898082
  speed: 0.41559779039258066
  max_abs_torque: 84.59783749651838
  min_normal_force_mg: 1.0916217598648812
  max_friction_ratio: 0.49999950249216402
  swing_clearance_mid: 0.14451147171218764
  cost_of_transport: 0.27099769069194996
  torque_cost: 3082.8195114130112
  zero_dynamics_eigenvalue: 0.45346274891470595
  impact_friction_ratio: 0.28587879875037658
  liftoff_velocity: 0.41278890534368567
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3082.82
  max_constraint_violation: 3.13118e-06
  feasible: true
  evaluations: 2227
  seconds: 0.542478
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: -6.30123e-07
  constraint.eigenvalue: -0.446537
  constraint.phase_velocity: -0.217649
  constraint.torque_q31: -0.816388
  constraint.torque_q32: -0.98384
  constraint.torque_q41: -0.682615
  constraint.torque_q42: -0.976657
  constraint.normal_force: -0.892343
  constraint.friction+: -6.2991e-07
  constraint.friction-: -0.416825
  constraint.torso: -0.567282
  constraint.contact_pull: 3.13118e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0259867
  constraint.corner_previous_front: -1.60649e-07
  constraint.corner_current_front: -2.62553
  constraint.clearance_mid: -1.89023
  constraint.swing_descent: -5.46374
  constraint.touchdown_forward: -6.45733e-13
  constraint.impact_friction+: -0.755608
  constraint.impact_friction-: -0.205874
  constraint.liftoff: -0.218659
  constraint.speed_min: -0.385338
