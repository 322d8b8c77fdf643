format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23803793722230093
  theta_minus: 0.34496049429639586
bezier:
  degree: 5
  coefficients:
    q31: [-0.18681934834047534, -0.0596904800297412, -0.088421588017626646, 0.19042023233063715, 0.037997713628813636, 0.14610233418674046]
    q32: [0.14610233418674046, 0.20942970745835204, -0.58778920373277377, -0.74970730297442156, -0.34983852360814832, -0.18681934834047534]
    q41: [0.021604420299892561, 0.037567368624274317, 0, 0, 0.40758696892070712, 0.52175791828285456]
    q42: [0.52175791828285456, 0.62306546112966121, 1.6242274739754605, 0.78707147845196568, 0, 0.021604420299892561]
properties:
  dtheta_plus: 0.93407451021275001
  step_length: 0.44999999999999996
  step_height: -0.050000000000000003
  step_duration: 1.2881780758242412
  speed: 0.34933058436976372
  max_abs_torque: 37.386355510052454
  min_normal_force_mg: 0.97795395396966023
  max_friction_ratio: 0.42694718684621419
  swing_clearance_mid: 0.072467555898339697
  cost_of_transport: 0.17014116556250786
  torque_cost: 900.21559522323025
  zero_dynamics_eigenvalue: 0.56123562236309432
  impact_friction_ratio: 0.20086426090009482
  liftoff_velocity: 0.45435365456588778
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 900.216
  max_constraint_violation: 3.16888e-06
  feasible: true
  evaluations: 749
  seconds: 0.183464
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 2.70052e-07
  constraint.eigenvalue: -0.338764
  constraint.phase_velocity: -1.53915e-05
  constraint.torque_q31: -0.954981
  constraint.torque_q32: -0.959261
  constraint.torque_q41: -0.938265
  constraint.torque_q42: -0.994057
  constraint.normal_force: -0.77824
  constraint.friction+: -0.0834534
  constraint.friction-: -0.398207
  constraint.torso: -0.894811
  constraint.contact_pull: 1.64057e-07
  constraint.reach: -0.353976
  constraint.clearance: 3.16888e-06
  constraint.corner_previous_front: -0.0634397
  constraint.corner_current_front: -1.15248
  constraint.clearance_mid: -0.449351
  constraint.swing_descent: -4.58257
  constraint.touchdown_forward: -1.41897
  constraint.impact_friction+: -0.68714
  constraint.impact_friction-: -0.293278
  constraint.liftoff: -0.318627
  constraint.speed_min: -0.164432
