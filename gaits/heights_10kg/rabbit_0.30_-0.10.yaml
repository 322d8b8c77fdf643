format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.097242412971063258
  theta_minus: 0.30983357109350168
bezier:
  degree: 5
  coefficients:
    q31: [-0.072206338489743657, 0.10064123152629469, -0.02101178990034281, 0.19409190910460369, 0.045801531623471434, -0.029590653473588455]
    q32: [-0.029590653473588455, -0.18307806162388524, -0.74988326187034693, -0.57799406731312664, -0.29298110155979978, -0.072206338489743657]
    q41: [0.11630906055926142, -0.080170186377597666, 3.8862930411211367e-19, 0.042926303246257132, 0.51584784053272181, 0.84522965865608091]
    q42: [0.84522965865608091, 1.2620189881509865, 1.8, 1.7286076497582397, 0.80633879671129227, 0.11630906055926142]
properties:
  dtheta_plus: 0.64150880799620069
  step_length: 0.30000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.59578560300672445
  speed: 0.50353684024253609
  max_abs_torque: 21.618919579985587
  min_normal_force_mg: 0.19950690406625407
  max_friction_ratio: 0.22099121019604057
  swing_clearance_mid: 0.21041335855911131
  cost_of_transport: 0.23131137634413909
  torque_cost: 130.28297789631719
  zero_dynamics_eigenvalue: 0.35362790789681581
  impact_friction_ratio: 0.15782015630905483
  liftoff_velocity: 0.70686975389463302
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 130.283
  max_constraint_violation: 2.00269e-06
  feasible: true
  evaluations: 2632
  seconds: 0.953613
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.00269e-06
  constraint.eigenvalue: -0.546372
  constraint.phase_velocity: -4.28248
  constraint.torque_q31: -0.999189
  constraint.torque_q32: -0.994838
  constraint.torque_q41: -0.979228
  constraint.torque_q42: -0.995795
  constraint.normal_force: 9.26107e-07
  constraint.friction+: -0.0672235
  constraint.friction-: -0.132575
  constraint.torso: -0.861349
  constraint.clearance: -2.04255e-10
  constraint.corner_previous_front: -0.279237
  constraint.corner_current_front: -2.72897
  constraint.clearance_mid: -3.20827
  constraint.swing_descent: -8.24866
  constraint.impact_friction+: -0.649778
  constraint.impact_friction-: -0.337996
  constraint.liftoff: -0.488819
