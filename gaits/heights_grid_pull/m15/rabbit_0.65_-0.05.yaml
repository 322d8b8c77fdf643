format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34280554087862808
  theta_minus: 0.49658832372004169
bezier:
  degree: 5
  coefficients:
    q31: [-0.3760038501364712, -0.68500415625548761, 0.20828702052943282, 0.06090693049230151, 0.36364517032628396, 0.47224192628868911]
    q32: [0.47224192628868911, 0.11312065236592345, 0.18468843139371668, -1.4999999999999971, -0.46448030694288994, -0.3760038501364712]
    q41: [0.03294574689766442, 0.24428093527617056, 0, 0, 0, 0.015241923244683363]
    q42: [0.015241923244683363, 0.24550800878562079, 0.85046095127550891, 1.7388107110043678, 0, 0.03294574689766442]
properties:
  dtheta_plus: 0.78724283530502615
  step_length: 0.65000000000000002
  step_height: -0.050000000000000003
  step_duration: 1.4830040087139877
  speed: 0.43829955696725231
  max_abs_torque: 49.07646636364931
  min_normal_force_mg: 1.0753711293229224
  max_friction_ratio: 0.43874003228568259
  swing_clearance_mid: 0.068607634035464882
  cost_of_transport: 0.17021969544433066
  torque_cost: 1171.457500576721
  zero_dynamics_eigenvalue: 0.49944660297592508
  impact_friction_ratio: 0.31880759604976422
  liftoff_velocity: 0.4357900125625912
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1171.45
  max_constraint_violation: 3.45608e-06
  feasible: true
  evaluations: 989
  seconds: 0.242596
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -2.60026e-06
  constraint.eigenvalue: -0.400553
  constraint.phase_velocity: -0.275813
  constraint.torque_q31: -0.893109
  constraint.torque_q32: -0.960863
  constraint.torque_q41: -0.977359
  constraint.torque_q42: -0.993184
  constraint.normal_force: -0.877084
  constraint.friction+: -0.0716861
  constraint.friction-: -0.422794
  constraint.torso: -0.780618
  constraint.contact_pull: 3.45608e-06
  constraint.reach: -0.4
  constraint.clearance: -1.49684e-07
  constraint.corner_previous_front: -0.0605641
  constraint.corner_current_front: -0.959028
  constraint.clearance_mid: -0.372153
  constraint.swing_descent: -5.30979
  constraint.touchdown_forward: -7.85706e-09
  constraint.impact_friction+: -0.780122
  constraint.impact_friction-: -0.172632
  constraint.liftoff: -0.269901
  constraint.speed_min: -0.461049
