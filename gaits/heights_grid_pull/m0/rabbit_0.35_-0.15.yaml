format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19432221758248322
  theta_minus: 0.30205331075185232
bezier:
  degree: 5
  coefficients:
    q31: [-0.11965615189088433, -0.11161033293153479, -0.055083385222756569, 0.69407298687121388, -0.020666438445972095, -0.11536250438134851]
    q32: [-0.11536250438134851, -0.29412474558561252, -0.64767442804485453, -0.37820137905747192, -0.35155193217847069, -0.11965615189088433]
    q41: [0.21583623835040025, -0.085315841552344146, 0.021574841368250244, 0.40501264541736426, 1.0079356833691944, 1.2]
    q42: [1.2, 1.2591385726240658, 1.492718665867802, 1.8, 0.73707858938433557, 0.21583623835040025]
properties:
  dtheta_plus: 0.50293709936968001
  step_length: 0.34999999999999998
  step_height: -0.14999999999999999
  step_duration: 1.1666512681445347
  speed: 0.30000395967223942
  max_abs_torque: 66.039602140452061
  min_normal_force_mg: 0.81783507232243746
  max_friction_ratio: 0.36497022679486923
  swing_clearance_mid: 0.17290651432706727
  cost_of_transport: 0.57252893997267662
  torque_cost: 3588.9544848929527
  zero_dynamics_eigenvalue: 0.50100911133178949
  impact_friction_ratio: 0.093920732028542911
  liftoff_velocity: 0.29849563352132591
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3588.95
  max_constraint_violation: 3.09931e-06
  feasible: true
  evaluations: 2737
  seconds: 0.661205
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 1.06255e-06
  constraint.eigenvalue: -0.398991
  constraint.phase_velocity: -0.723486
  constraint.torque_q31: -0.944027
  constraint.torque_q32: -0.989421
  constraint.torque_q41: -0.807343
  constraint.torque_q42: -0.998516
  constraint.normal_force: -0.617865
  constraint.friction+: -0.113715
  constraint.friction-: -0.410913
  constraint.torso: -0.384973
  constraint.contact_pull: 1.84364e-06
  constraint.reach: -0.4
  constraint.clearance: -1.92883e-07
  constraint.corner_previous_front: -4.59504e-07
  constraint.corner_current_front: -3.17751
  constraint.clearance_mid: -2.45813
  constraint.swing_descent: -8.42621
  constraint.touchdown_forward: 3.09931e-06
  constraint.impact_friction+: -0.591318
  constraint.impact_friction-: -0.4043
  constraint.liftoff: -0.254417
  constraint.speed_min: -4.696e-06
