format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43266578255451454
  theta_minus: 0.39211407472341531
bezier:
  degree: 5
  coefficients:
    q31: [-1.2479956436747661, -1.8769380741741069, -0.97232677813081603, 0.93033624293270079, 0.12100861953310783, 0.019766682445365169]
    q32: [0.019766682445365169, -0.27318910132051616, 0.69733682547803755, -1.5, -1.5, -1.2479956436747661]
    q41: [0.99536430411085786, 1.4491323628399535, 0, 0, 0.26932632038892779, 0.10939936642645509]
    q42: [0.10939936642645509, -0.077397702813266883, 1.8, 1.7388008082263866, 1.795677102251807, 0.99536430411085786]
properties:
  dtheta_plus: 0.76511292764337135
  step_length: 0.60000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.3911204220555311
  speed: 0.4313070173417734
  max_abs_torque: 119.74929560506482
  min_normal_force_mg: 0.92816345681105628
  max_friction_ratio: 0.44513960431027189
  swing_clearance_mid: 0.20693842867582013
  cost_of_transport: 0.52936837144807336
  torque_cost: 6150.9423065421915
  zero_dynamics_eigenvalue: 0.42238624601749925
  impact_friction_ratio: 0.054552036833575311
  liftoff_velocity: 0.098921913298840813
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6150.93
  max_constraint_violation: 6.08181e-06
  feasible: true
  evaluations: 4794
  seconds: 1.19387
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -6.08181e-06
  constraint.eigenvalue: -0.477614
  constraint.phase_velocity: -2.42397
  constraint.torque_q31: -0.791577
  constraint.torque_q32: -0.783619
  constraint.torque_q41: -0.362665
  constraint.torque_q42: -0.964352
  constraint.normal_force: -0.728163
  constraint.friction+: -0.0569433
  constraint.friction-: -0.102007
  constraint.torso: 6.035e-06
  constraint.clearance: -1.5683e-07
  constraint.corner_current_back: -3.83004
  constraint.corner_target_near: -1.90634
  constraint.clearance_mid: -3.13877
  constraint.swing_descent: -13.8055
  constraint.impact_friction+: -0.553729
  constraint.impact_friction-: -0.444787
  constraint.liftoff: -0.0923282
  constraint.speed_min: -0.437814
