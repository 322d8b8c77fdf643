format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11783125263410785
  theta_minus: 0.60053505946738439
bezier:
  degree: 5
  coefficients:
    q31: [-0.070466285308780116, 0.16138775481701306, -0.042866721949586212, 0.31288908082460731, 0.23131901138017391, 0.25454289748835474]
    q32: [0.25454289748835474, 0.14290917987387247, -0.76981065015201733, -0.44131275080194948, -0.39314153366399374, -0.070466285308780116]
    q41: [0.12272544809730952, -0.14001195275980666, 0, 0.23866969351311995, 0.65055984482080131, 0.90943970670602425]
    q42: [0.90943970670602425, 1.2524370065750325, 1.8, 1.8, 1.2135093548019684, 0.12272544809730952]
properties:
  dtheta_plus: 0.87807249510495733
  step_length: 0.49999999999999994
  step_height: -0.20000000000000001
  step_duration: 0.65732924783888713
  speed: 0.76065381487870609
  max_abs_torque: 37.710509101253564
  min_normal_force_mg: 0.19891416053415928
  max_friction_ratio: 0.3072578285135561
  swing_clearance_mid: 0.23578631273150258
  cost_of_transport: 0.29894671993491023
  torque_cost: 252.22462732429079
  zero_dynamics_eigenvalue: 0.24104932245315458
  impact_friction_ratio: 0.18560061985858947
  liftoff_velocity: 0.68117075014132922
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 252.225
  max_constraint_violation: 2.02996e-06
  feasible: true
  evaluations: 597
  seconds: 0.136368
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: 5.34619e-07
  constraint.eigenvalue: -0.658951
  constraint.phase_velocity: -10.0159
  constraint.torque_q31: -0.993809
  constraint.torque_q32: -0.988364
  constraint.torque_q41: -0.98972
  constraint.torque_q42: -0.936796
  constraint.normal_force: 2.02996e-06
  constraint.friction+: -0.0845628
  constraint.friction-: -0.0773947
  constraint.torso: -0.818787
  constraint.clearance: 3.84108e-07
  constraint.corner_previous_front: -0.0183716
  constraint.corner_current_front: -3.95613
  constraint.clearance_mid: -3.71573
  constraint.swing_descent: -6.00855
  constraint.impact_friction+: -0.674089
  constraint.impact_friction-: -0.30912
  constraint.liftoff: -0.259189
  constraint.speed_min: -1.53551
