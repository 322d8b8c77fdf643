format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37573715857890533
  theta_minus: 0.20351277369250795
bezier:
  degree: 5
  coefficients:
    q31: [-1.2493964495402521, -2.0316322330836671, -0.83655192168963888, -0.13046073582580231, 0.23696195594237918, -0.29247232226358105]
    q32: [-0.29247232226358105, -1.1576402273925432, 1.5, -1.4999999999995892, -1.5, -1.2493964495402521]
    q41: [1.2000012, 1.6234437585839645, 2.1565033396162003e-11, 0.99491817550524086, 0, 0.44465280998948425]
    q42: [0.44465280998948425, 1.0981123231042382, 1.7999999999827043, 1.8, 1.7999999999853737, 1.2000012]
properties:
  dtheta_plus: 0.27606546915699953
  step_length: 0.39999999999999991
  step_height: 0.14999999999999999
  step_duration: 465331.33522679715
  speed: 8.5960254493724239e-07
  max_abs_torque: 119.07305237394269
  min_normal_force_mg: 1.0761963711877067
  max_friction_ratio: 0.27963567343463214
  swing_clearance_mid: 0.30276198057393183
  cost_of_transport: 1.06320949591419
  torque_cost: 4724474761.9313583
  zero_dynamics_eigenvalue: 0.42665303550436862
  impact_friction_ratio: 0.24885464501456292
  liftoff_velocity: 0.04498697097140314
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 26491.1
  max_constraint_violation: 0.313962
  feasible: false
  evaluations: 748
  seconds: 0.135017
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -0.313962
  constraint.eigenvalue: -0.473347
  constraint.phase_velocity: -0.875027
  constraint.torque_q31: 3.48826e-05
  constraint.torque_q32: -0.641738
  constraint.torque_q41: 3.99943e-06
  constraint.torque_q42: -0.976652
  constraint.normal_force: -0.689524
  constraint.friction+: -0.197491
  constraint.friction-: -0.1259
  constraint.torso: 0.00603925
  constraint.contact_pull: 5.31201e-06
  constraint.reach: 9.96923e-07
  constraint.clearance: 0.0589993
  constraint.corner_current_back: -4.52932
  constraint.corner_target_near: -2.26386
  constraint.clearance_mid: -5.05524
  constraint.swing_descent: -22.5866
  constraint.touchdown_forward: -8.55496
  constraint.impact_friction+: -0.243712
  constraint.impact_friction-: -0.726691
  constraint.liftoff: -0.108416
  constraint.speed_min: 0.000113409
