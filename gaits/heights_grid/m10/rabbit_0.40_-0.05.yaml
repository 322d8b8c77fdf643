format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16358339486618045
  theta_minus: 0.35118526252230736
bezier:
  degree: 5
  coefficients:
    q31: [-0.18128880381272491, 0.043584366634312477, 0.097326484883432027, 0.070324241987160543, 0.21208122164555027, 0.21406632186117655]
    q32: [0.21406632186117655, 0.099748242944050478, -0.31622983625516032, -0.86296676300659758, -0.49354634784012374, -0.18128880381272491]
    q41: [0.14814310786975945, -0.060996719016888162, 0, 1.3571585397382027e-17, 0.096821400802497543, 0.38697017129893219]
    q42: [0.38697017129893219, 0.81531812672026793, 1.8, 1.8, 0.98471717764998112, 0.14814310786975945]
properties:
  dtheta_plus: 0.98409663079895215
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.60864468127152449
  speed: 0.65719788952128322
  max_abs_torque: 10.938201286387962
  min_normal_force_mg: 0.20000036638491442
  max_friction_ratio: 0.50004143901817599
  swing_clearance_mid: 0.21275835986893357
  cost_of_transport: 0.13275373400423909
  torque_cost: 61.711422498164751
  zero_dynamics_eigenvalue: 0.48406844431594576
  impact_friction_ratio: 0.27323383598807743
  liftoff_velocity: 0.69492912832676734
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 61.7114
  max_constraint_violation: 8.23217e-06
  feasible: true
  evaluations: 816
  seconds: 0.191772
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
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
  constraint.periodicity: 4.16323e-07
  constraint.eigenvalue: -0.415932
  constraint.phase_velocity: -8.72272
  constraint.torque_q31: -0.998477
  constraint.torque_q32: -0.994682
  constraint.torque_q41: -0.999155
  constraint.torque_q42: -0.995696
  constraint.normal_force: -6.82295e-07
  constraint.friction+: 8.23217e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.898846
  constraint.clearance: 7.16353e-07
  constraint.corner_previous_front: -0.501028
  constraint.corner_current_front: -3.01566
  constraint.clearance_mid: -3.25517
  constraint.swing_descent: -4.21454
  constraint.impact_friction+: -0.745892
  constraint.impact_friction-: -0.218748
  constraint.liftoff: -0.42549
  constraint.speed_min: -1.19066
