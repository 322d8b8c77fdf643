format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1375876984269957
  theta_minus: 0.54709137369197092
bezier:
  degree: 5
  coefficients:
    q31: [-0.10185711108016329, 0.11492621488631471, -0.0071101907595339355, 0.31101255922861881, 0.25419792603202651, 0.28884641392739607]
    q32: [0.28884641392739607, 0.17638606306844851, -0.59368410588057841, -0.56913895501769274, -0.42097438297518786, -0.10185711108016329]
    q41: [0.11852275440344677, -0.075365512206367211, 0, 0.030253693874722938, 0.44723941149641622, 0.70647384862626139]
    q42: [0.70647384862626139, 1.0911696906993216, 1.8, 1.8, 1.1275416295991676, 0.11852275440344677]
properties:
  dtheta_plus: 0.99666335730837141
  step_length: 0.50000000000000011
  step_height: -0.14999999999999999
  step_duration: 0.6207088955544029
  speed: 0.80553058540173106
  max_abs_torque: 28.546706649817263
  min_normal_force_mg: 0.19347447365712966
  max_friction_ratio: 0.35297844996627237
  swing_clearance_mid: 0.23243916450366681
  cost_of_transport: 0.22261522492973337
  torque_cost: 157.70504227250174
  zero_dynamics_eigenvalue: 0.30522642128019356
  impact_friction_ratio: 0.21650809119037104
  liftoff_velocity: 0.74879711002732419
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 157.704
  max_constraint_violation: 6.62055e-06
  feasible: true
  evaluations: 648
  seconds: 0.105583
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -6.62055e-06
  constraint.eigenvalue: -0.594774
  constraint.phase_velocity: -12.5919
  constraint.torque_q31: -0.997191
  constraint.torque_q32: -0.989328
  constraint.torque_q41: -0.975194
  constraint.torque_q42: -0.963781
  constraint.normal_force: 4.55583e-06
  constraint.friction+: -0.0631342
  constraint.friction-: -0.126965
  constraint.torso: -0.84168
  constraint.reach: -0.4
  constraint.clearance: -4.62571e-08
  constraint.corner_previous_front: -0.0766291
  constraint.corner_current_front: -3.66569
  constraint.clearance_mid: -3.64878
  constraint.swing_descent: -5.16959
  constraint.impact_friction+: -0.700283
  constraint.impact_friction-: -0.277072
  constraint.liftoff: -0.313368
  constraint.speed_min: -1.68512
