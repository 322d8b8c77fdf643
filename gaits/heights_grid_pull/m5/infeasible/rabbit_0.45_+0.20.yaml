format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56188056226205352
  theta_minus: 0.094436788440379171
bezier:
  degree: 5
  coefficients:
    q31: [-1.2733085043229799, -2.1326878515113021, -0.58782638752210226, 0.49251717886283752, 0.40651914704846903, -0.17711620184605739]
    q32: [-0.17711620184605739, -1.0588402035013578, 1.0143374919722636, -1.4267916974799741, -1.4999999999382196, -1.2733085043229799]
    q41: [0.99372262961578217, 1.1519991232634941, 0, 0, 0, 0.11397272606680235]
    q42: [0.11397272606680235, 0.28727098998389106, 1.8, 1.7999999999924554, 1.8, 0.99372262961578217]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999996
  step_height: 0.20000000000000001
  step_duration: 656317.3507024307
  speed: 6.8564391832454619e-07
  max_abs_torque: 173.31269743561157
  min_normal_force_mg: 0.34314154463299162
  max_friction_ratio: 1.9330706523005921
  swing_clearance_mid: 0.19330964711593612
  cost_of_transport: 1.784510427041442
  torque_cost: 12838624681.837412
  zero_dynamics_eigenvalue: 0.48212146394022776
  impact_friction_ratio: 0.018800293104619302
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.21218e+10
  max_constraint_violation: 282.686
  feasible: false
  evaluations: 1028
  seconds: 0.332175
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.13465
  constraint.eigenvalue: -0.417879
  constraint.phase_velocity: 282.686
  constraint.torque_q31: 0.307114
  constraint.torque_q32: -0.462108
  constraint.torque_q41: -0.632492
  constraint.torque_q42: -0.977555
  constraint.normal_force: -0.144799
  constraint.friction+: -0.428849
  constraint.friction-: 0.560826
  constraint.torso: -0.0637908
  constraint.contact_pull: -0.344799
  constraint.reach: -0.106976
  constraint.clearance: 0.229159
  constraint.corner_current_back: -4.43943
  constraint.corner_target_near: -2.76679
  constraint.clearance_mid: -2.86619
  constraint.swing_descent: -23.6043
  constraint.touchdown_forward: -7.65694
  constraint.impact_friction+: -0.481115
  constraint.impact_friction-: -0.518709
  constraint.liftoff: -0.218947
  constraint.speed_min: 0.999997
