format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31626513870777884
  theta_minus: 0.22544665535252606
bezier:
  degree: 5
  coefficients:
    q31: [-1.0586359244831427, -1.7708408759918632, -0.48042691290209449, -0.041371041740195048, 0.38931342047060635, -0.12258990088493582]
    q32: [-0.12258990088493582, -0.9228435980905787, 1.5, -1.5, -1.4999970000014999, -1.0586359244831427]
    q41: [0.94249132345009878, 1.0152458870245724, 2.2995250452059746e-17, 1.9870122393165005e-17, 0, 0.15382286437429482]
    q42: [0.15382286437429482, 0.37126655542384973, 1.8, 1.0845531042474583, 1.8, 0.94249132345009878]
properties:
  dtheta_plus: 0.3575380461368719
  step_length: 0.39999999999999986
  step_height: 0.10000000000000001
  step_duration: 1.3333635355169249
  speed: 0.29999320466261731
  max_abs_torque: 88.036054653618805
  min_normal_force_mg: 1.2162405175223536
  max_friction_ratio: 0.28091373182644819
  swing_clearance_mid: 0.23004220640224401
  cost_of_transport: 0.80070855540016939
  torque_cost: 8644.4994879077731
  zero_dynamics_eigenvalue: 0.58391901788369827
  impact_friction_ratio: 0.29669044204581008
  liftoff_velocity: 0.11383220860922696
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8644.55
  max_constraint_violation: 4.80284e-06
  feasible: true
  evaluations: 4169
  seconds: 1.12201
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: -8.9052e-07
  constraint.eigenvalue: -0.316081
  constraint.phase_velocity: -1.21384
  constraint.torque_q31: -0.82014
  constraint.torque_q32: -0.905826
  constraint.torque_q41: -0.65554
  constraint.torque_q42: -0.986123
  constraint.normal_force: -1.01624
  constraint.friction+: -0.510207
  constraint.friction-: -0.358992
  constraint.torso: -5.52218e-08
  constraint.clearance: 3.03991e-07
  constraint.corner_current_back: -3.21532
  constraint.corner_target_near: -2.5123
  constraint.clearance_mid: -3.60084
  constraint.swing_descent: -26.2446
  constraint.impact_friction+: -0.194912
  constraint.impact_friction-: -0.763783
  constraint.liftoff: -0.248541
  constraint.speed_min: 4.80284e-06
