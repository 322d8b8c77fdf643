format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27176835200542349
  theta_minus: 0.18336997656399889
bezier:
  degree: 5
  coefficients:
    q31: [-0.7928302729748401, -0.80833616837083844, -0.39997813214484762, 0.34185987207070856, -0.087325008016983688, -0.10757807148500968]
    q32: [-0.10757807148500968, -0.35313302095847876, -0.39855813709125171, -1.5, -1.4999999999999996, -0.7928302729748401]
    q41: [0.61797338124353418, 0.47027772984077121, 0, 3.7074028590345807e-16, 3.1526354538568245e-17, 0.15774563540271827]
    q42: [0.15774563540271827, 0.42760550146070397, 1.8, 1.453534601462835, 1.7999999999999994, 0.61797338124353418]
properties:
  dtheta_plus: 0.5471204578346085
  step_length: 0.34999999999999992
  step_height: 0.050000000000000003
  step_duration: 1.1665808818868071
  speed: 0.30002206056550162
  max_abs_torque: 50.784378520287596
  min_normal_force_mg: 0.9796998827611938
  max_friction_ratio: 0.26447289637575111
  swing_clearance_mid: 0.18824009292769306
  cost_of_transport: 0.46780896365912927
  torque_cost: 2546.3752144445366
  zero_dynamics_eigenvalue: 0.6029584512720636
  impact_friction_ratio: 0.0025531249615985078
  liftoff_velocity: 0.32717926657408558
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2546.36
  max_constraint_violation: 9.58624e-06
  feasible: true
  evaluations: 1666
  seconds: 0.419247
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 9.58624e-06
  constraint.eigenvalue: -0.297042
  constraint.phase_velocity: -0.86019
  constraint.torque_q31: -0.886759
  constraint.torque_q32: -0.967021
  constraint.torque_q41: -0.898165
  constraint.torque_q42: -0.968674
  constraint.normal_force: -0.779705
  constraint.friction+: -0.230749
  constraint.friction-: -0.466344
  constraint.torso: -0.528736
  constraint.contact_pull: -0.375295
  constraint.reach: 1.12554e-06
  constraint.clearance: 9.13666e-07
  constraint.corner_current_back: -2.96118
  constraint.corner_target_near: -3.51704
  constraint.clearance_mid: -2.7648
  constraint.swing_descent: -19.5454
  constraint.touchdown_forward: -6.75178e-08
  constraint.impact_friction+: -0.502551
  constraint.impact_friction-: -0.497445
  constraint.liftoff: -0.390716
  constraint.speed_min: 6.86709e-06
