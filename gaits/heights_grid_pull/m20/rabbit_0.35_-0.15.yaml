format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18321628711869198
  theta_minus: 0.31251966424337846
bezier:
  degree: 5
  coefficients:
    q31: [-0.21844774972128519, -0.15048300771505049, -0.18292848180474666, 0.36702956122778457, -0.22339314659321016, -0.22472319076782346]
    q32: [-0.22472319076782346, -0.34413245409329768, -1.0963283911184731, -0.71776612832415021, -0.58811545316181124, -0.21844774972128519]
    q41: [0.17025822372546642, -0.064349298745293909, 0, 0.32511971786391802, 0.97904130972333525, 1.1742810085426838]
    q42: [1.1742810085426838, 1.3111965741702167, 1.6997719091520538, 1.6152083897829363, 0.77927799012579768, 0.17025822372546642]
properties:
  dtheta_plus: 0.48218354367511718
  step_length: 0.34999999999999998
  step_height: -0.14999999999999999
  step_duration: 1.1666663038992244
  speed: 0.30000009328308558
  max_abs_torque: 90.260770200901632
  min_normal_force_mg: 1.166015467732918
  max_friction_ratio: 0.39963601973019408
  swing_clearance_mid: 0.18182215514687344
  cost_of_transport: 0.76254093041357673
  torque_cost: 5704.2287359794136
  zero_dynamics_eigenvalue: 0.43617301634220568
  impact_friction_ratio: 0.10584389841002777
  liftoff_velocity: 0.34571743651391001
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5704.22
  max_constraint_violation: 3.19994e-06
  feasible: true
  evaluations: 2516
  seconds: 0.399915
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
  constraint.periodicity: -2.28042e-06
  constraint.eigenvalue: -0.463827
  constraint.phase_velocity: -0.450948
  constraint.torque_q31: -0.928851
  constraint.torque_q32: -0.961303
  constraint.torque_q41: -0.642806
  constraint.torque_q42: -0.998482
  constraint.normal_force: -0.967406
  constraint.friction+: -0.123605
  constraint.friction-: -0.630432
  constraint.torso: -0.789298
  constraint.contact_pull: 3.19994e-06
  constraint.reach: -0.4
  constraint.clearance: -2.16493e-14
  constraint.corner_previous_front: -2.9452e-11
  constraint.corner_current_front: -3.53543
  constraint.clearance_mid: -2.63644
  constraint.swing_descent: -8.25038
  constraint.touchdown_forward: -3.57006e-14
  constraint.impact_friction+: -0.602479
  constraint.impact_friction-: -0.391967
  constraint.liftoff: -0.246134
  constraint.speed_min: -9.92486e-06
