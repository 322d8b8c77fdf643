format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15577381292367987
  theta_minus: 0.72892648659027071
bezier:
  degree: 5
  coefficients:
    q31: [-0.11062862447460653, 0.11425561638576509, 0.10615052780278664, 0.35807853329265871, 0.52440158107772727, 0.66939756775942316]
    q32: [0.66939756775942316, 0.54490172215773125, -0.22056122286579624, -0.59273185118794769, -0.50984703131125841, -0.11062862447460653]
    q41: [0.1101104669754642, -0.047792439608202397, 1.8649338308604337e-16, 1.4649251519539383e-16, 0.16547063283438138, 0.31945868153530599]
    q42: [0.31945868153530599, 0.73403759389322853, 1.8, 1.8, 1.4094803257567197, 0.1101104669754642]
properties:
  dtheta_plus: 1.3150589450443906
  step_length: 0.65000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.58502775354960435
  speed: 1.1110584003172197
  max_abs_torque: 45.721893755479201
  min_normal_force_mg: 0.19697695525864645
  max_friction_ratio: 0.41595521928934898
  swing_clearance_mid: 0.25122330973466966
  cost_of_transport: 0.22762922776381406
  torque_cost: 165.24903868998672
  zero_dynamics_eigenvalue: 0.30437334281027978
  impact_friction_ratio: 0.24556097700153054
  liftoff_velocity: 0.7796565483816128
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 165.249
  max_constraint_violation: 7.4088e-06
  feasible: true
  evaluations: 510
  seconds: 0.0832185
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -5.52805e-06
  constraint.eigenvalue: -0.595627
  constraint.phase_velocity: -27.545
  constraint.torque_q31: -0.992664
  constraint.torque_q32: -0.995016
  constraint.torque_q41: -0.99538
  constraint.torque_q42: -0.907089
  constraint.normal_force: 7.4088e-06
  constraint.friction+: -0.0385899
  constraint.friction-: -0.14231
  constraint.torso: -0.832999
  constraint.clearance: -2.24094e-07
  constraint.corner_previous_front: -0.0471671
  constraint.corner_current_front: -3.92748
  constraint.clearance_mid: -4.02447
  constraint.swing_descent: -4.20075
  constraint.impact_friction+: -0.72405
  constraint.impact_friction-: -0.247098
  constraint.liftoff: -0.264418
  constraint.speed_min: -2.70354
