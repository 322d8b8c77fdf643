format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59979364735690299
  theta_minus: 0.35051814472892046
bezier:
  degree: 5
  coefficients:
    q31: [-1.3880161113898368, -2.6738543412927838, -0.24088827430671592, -0.36228598545394802, 0.69714326140751637, 0.083129499467909568]
    q32: [0.083129499467909568, -0.99131610262632275, 0.61664964966280955, -1.5, -1.5, -1.3880161113898368]
    q41: [1.1746916272048833, 1.7625146453096674, 2.9896883579905165e-10, 0.27581639774252009, 2.9690223196654486e-10, 0.13302398966103723]
    q42: [0.13302398966103723, 0.37280936839913148, 1.7999999999872409, 1.7999999998997256, 1.7999999999659428, 1.1746916272048833]
properties:
  dtheta_plus: 0.21069325888769638
  step_length: 0.65000000000000036
  step_height: 0.20000000000000001
  step_duration: 918634.94406423217
  speed: 7.075716030616744e-07
  max_abs_torque: 51.202985222205811
  min_normal_force_mg: 0.62003080741167882
  max_friction_ratio: 0.38504371529074422
  swing_clearance_mid: 0.21334516111569451
  cost_of_transport: 0.5750731188497854
  torque_cost: 2174863510.6437402
  zero_dynamics_eigenvalue: 0.31649941024456518
  impact_friction_ratio: 0.038313691834689606
  liftoff_velocity: 0.035714442364156954
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.21643e+08
  max_constraint_violation: 13.4309
  feasible: false
  evaluations: 1626
  seconds: 0.443503
  nlopt_status: 3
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
  constraint.periodicity: -0.638963
  constraint.eigenvalue: -0.583501
  constraint.phase_velocity: 13.4309
  constraint.torque_q31: -0.599791
  constraint.torque_q32: -0.930576
  constraint.torque_q41: -0.627273
  constraint.torque_q42: -0.988301
  constraint.normal_force: -0.399976
  constraint.friction+: -0.318269
  constraint.friction-: 0.00309405
  constraint.torso: 0.0719876
  constraint.contact_pull: 0.368688
  constraint.reach: -0.342901
  constraint.clearance: 0.182664
  constraint.corner_current_back: -4.36451
  constraint.corner_target_near: -1.90372
  constraint.clearance_mid: -3.2669
  constraint.swing_descent: -18.5541
  constraint.touchdown_forward: -3.97836
  constraint.impact_friction+: -0.461348
  constraint.impact_friction-: -0.537919
  constraint.liftoff: -0.111833
  constraint.speed_min: 0.999993
