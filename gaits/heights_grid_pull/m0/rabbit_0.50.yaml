format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31517636583375896
  theta_minus: 0.32111346039571559
bezier:
  degree: 5
  coefficients:
    q31: [-0.60195077425085142, -0.80316050486466184, -0.55558573661244748, 0.51238758188921019, 0.042516271118239489, 0.094409930796913871]
    q32: [0.094409930796913871, -0.0073712972000881949, -0.55997688880658925, -0.57368415279110663, -0.61982750415660537, -0.60195077425085142]
    q41: [0.1251274484139562, 0.42488922841890231, 0.0012844994147710738, 0, 0, 0.0049856907773747688]
    q42: [0.0049856907773747688, 0.075676502140656812, 1.6624798208453981, 1.7630053141171285, 0.053573540583026047, 0.1251274484139562]
properties:
  dtheta_plus: 0.85230447581939994
  step_length: 0.5
  step_duration: 1.1856461613715419
  speed: 0.42171097608211017
  max_abs_torque: 30.895101872663751
  min_normal_force_mg: 0.70772089780712222
  max_friction_ratio: 0.47765742060905791
  swing_clearance_mid: 0.12931908440151552
  cost_of_transport: 0.10300107640427281
  torque_cost: 553.64004863854859
  zero_dynamics_eigenvalue: 0.64761212161240467
  impact_friction_ratio: 0.24278191613871994
  liftoff_velocity: 0.35331669011206368
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 553.638
  max_constraint_violation: 5.33668e-06
  feasible: true
  evaluations: 5962
  seconds: 1.45578
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.39256e-06
  constraint.eigenvalue: -0.252388
  constraint.phase_velocity: -1.75479
  constraint.torque_q31: -0.957577
  constraint.torque_q32: -0.99123
  constraint.torque_q41: -0.989641
  constraint.torque_q42: -0.966878
  constraint.normal_force: -0.50772
  constraint.friction+: -0.0158116
  constraint.friction-: -0.212034
  constraint.torso: -0.470166
  constraint.contact_pull: 5.33668e-06
  constraint.reach: -0.4
  constraint.clearance: -4.368e-07
  constraint.clearance_mid: -1.58638
  constraint.swing_descent: -3.85242
  constraint.touchdown_forward: 1.27808e-07
  constraint.impact_friction+: -0.721814
  constraint.impact_friction-: -0.249957
  constraint.liftoff: -0.292123
  constraint.speed_min: -0.405747
