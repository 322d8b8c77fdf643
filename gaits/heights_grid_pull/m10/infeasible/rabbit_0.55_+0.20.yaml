format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59259795591572628
  theta_minus: 0.19713536127459869
bezier:
  degree: 5
  coefficients:
    q31: [-1.2631280987126206, -2.4945686200685961, -0.27833369795387702, -0.52652706897276658, 0.6335779869272522, -0.006331817566794129]
    q32: [-0.006331817566794129, -1.1423148857636019, 1.1261550689715727, -1.4286606062287295, -1.4999999970283802, -1.2631280987126206]
    q41: [0.9882462689250644, 1.3162042019103435, 1.4509724428901638e-09, 0.10369707770101239, 4.7842319689239687e-10, 0.054120341014061525]
    q42: [0.054120341014061525, 0.1894511544123596, 1.8, 1.8, 1.7989861822819961, 0.9882462689250644]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000027
  step_height: 0.20000000000000001
  step_duration: 789733.31719032279
  speed: 6.9643763030888098e-07
  max_abs_torque: 62.076624128986509
  min_normal_force_mg: 0.83818600786811326
  max_friction_ratio: 0.37088656084149624
  swing_clearance_mid: 0.23887217280933837
  cost_of_transport: 0.63478235119435822
  torque_cost: 2538226670.5782986
  zero_dynamics_eigenvalue: 0.44299841955813463
  impact_friction_ratio: 0.01214480285794136
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.62675e+08
  max_constraint_violation: 5.71765
  feasible: false
  evaluations: 1800
  seconds: 0.503794
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.814741
  constraint.eigenvalue: -0.457002
  constraint.phase_velocity: 5.71765
  constraint.torque_q31: 0.0962881
  constraint.torque_q32: -0.776521
  constraint.torque_q41: -0.617253
  constraint.torque_q42: -0.977612
  constraint.normal_force: -0.440002
  constraint.friction+: -0.138979
  constraint.friction-: 0.0528294
  constraint.torso: 0.0779962
  constraint.contact_pull: 0.915931
  constraint.reach: -0.167338
  constraint.clearance: 0.196209
  constraint.corner_current_back: -4.49301
  constraint.corner_target_near: -1.99752
  constraint.clearance_mid: -3.77744
  constraint.swing_descent: -23.6802
  constraint.touchdown_forward: -9.00451
  constraint.impact_friction+: -0.487819
  constraint.impact_friction-: -0.512107
  constraint.liftoff: -0.161176
  constraint.speed_min: 0.999991
