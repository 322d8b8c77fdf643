format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12947926651712197
  theta_minus: 0.40538059170752905
bezier:
  degree: 5
  coefficients:
    q31: [-0.11072054928979229, 0.086220108622839089, 0.038840089221080176, 0.21176208577315581, 0.16380785556513214, 0.14008415645838018]
    q32: [0.14008415645838018, 0.0017459818602581501, -0.53798449918371316, -0.67089229211540136, -0.3740145355311088, -0.11072054928979229]
    q41: [0.12201171000618176, -0.06809724762688403, 3.0089574901788138e-17, 4.7178941068676478e-17, 0.38439753198830556, 0.69012201495913883]
    q42: [0.69012201495913883, 1.1183970661623377, 1.8, 1.8, 0.92587148092475591, 0.12201171000618176]
properties:
  dtheta_plus: 0.85980151587143283
  step_length: 0.40000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.6058343290648025
  speed: 0.66024650768380999
  max_abs_torque: 11.861407203803079
  min_normal_force_mg: 0.19200841066016042
  max_friction_ratio: 0.29001674117834647
  swing_clearance_mid: 0.22179103052598775
  cost_of_transport: 0.1708547264618577
  torque_cost: 92.81514337960715
  zero_dynamics_eigenvalue: 0.35885298743532085
  impact_friction_ratio: 0.21204051596727755
  liftoff_velocity: 0.74662370480808515
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.8144
  max_constraint_violation: 7.15166e-06
  feasible: true
  evaluations: 697
  seconds: 0.193257
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -7.15166e-06
  constraint.eigenvalue: -0.541147
  constraint.phase_velocity: -8.69869
  constraint.torque_q31: -0.998926
  constraint.torque_q32: -0.995757
  constraint.torque_q41: -0.993747
  constraint.torque_q42: -0.995092
  constraint.normal_force: 3.30128e-06
  constraint.friction+: -0.0547988
  constraint.friction-: -0.144716
  constraint.clearance: -1.10687e-07
  constraint.corner_previous_front: -0.232473
  constraint.corner_current_front: -3.18993
  constraint.clearance_mid: -3.43582
  constraint.swing_descent: -5.78991
  constraint.impact_friction+: -0.696554
  constraint.impact_friction-: -0.281696
  constraint.liftoff: -0.406964
