format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50696131824413393
  theta_minus: 0.25901968673435405
bezier:
  degree: 5
  coefficients:
    q31: [-1.2317769155316614, -2.1679373119499159, -0.49716685595481375, 0.075508478435145784, 0.37153409548531835, -0.049285524636504902]
    q32: [-0.049285524636504902, -0.87810527091026203, 0.93530642088848548, -0.63292620990149229, -1.4999999999584963, -1.2317769155316614]
    q41: [0.94972268892246958, 1.3560497705668824, 0, 7.913342377208199e-11, 7.74420180760238e-11, 0.11670191708913294]
    q42: [0.11670191708913294, 0.33353116519363502, 1.8, 1.7999999999940168, 1.7999999999894494, 0.94972268892246958]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000016
  step_height: 0.14999999999999999
  step_duration: 765981.00497848541
  speed: 7.1803347135931701e-07
  max_abs_torque: 66.981059069217821
  min_normal_force_mg: 1.1916897722438948
  max_friction_ratio: 0.32269230394878018
  swing_clearance_mid: 0.31470653686715888
  cost_of_transport: 0.56152956696925538
  torque_cost: 2828720224.3856401
  zero_dynamics_eigenvalue: 0.45926643087704994
  impact_friction_ratio: 0.025542449686938532
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8.47059e+07
  max_constraint_violation: 3.24654
  feasible: false
  evaluations: 2664
  seconds: 0.47615
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -0.605758
  constraint.eigenvalue: -0.440734
  constraint.phase_velocity: 3.24654
  constraint.torque_q31: -0.352123
  constraint.torque_q32: -0.883113
  constraint.torque_q41: -0.479469
  constraint.torque_q42: -0.981767
  constraint.normal_force: -0.845589
  constraint.friction+: -0.500749
  constraint.friction-: -0.118824
  constraint.torso: 0.00017021
  constraint.contact_pull: 0.000361115
  constraint.reach: -0.4
  constraint.clearance: 0.121244
  constraint.corner_current_back: -4.58761
  constraint.corner_target_near: -0.916976
  constraint.clearance_mid: -5.29413
  constraint.swing_descent: -18.1807
  constraint.touchdown_forward: -1.96288
  constraint.impact_friction+: -0.525371
  constraint.impact_friction-: -0.474303
  constraint.liftoff: -0.118003
  constraint.speed_min: 0.999988
