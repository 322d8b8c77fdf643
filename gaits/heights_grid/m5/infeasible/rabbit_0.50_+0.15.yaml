format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39979963283049524
  theta_minus: 0.30606645759004925
bezier:
  degree: 5
  coefficients:
    q31: [-1.1816662219721397, -2.5967318292539789, 1.1965140775191301, -1.4953001216364372, 0.41669036834783296, 0.11300014112579038]
    q32: [0.11300014112579038, -0.32035224534708312, 1.1560357596906081, -1.4999999999999178, -1.4999999999999671, -1.1816662219721397]
    q41: [1.1776005453547709, 1.2963924010186876, 0, 0, 1.7999999999999092, 0]
    q42: [0, -1.900382385700812, 1.8, 1.6066195945182649, 1.8, 1.1776005453547709]
properties:
  dtheta_plus: 0.34080891681259479
  step_length: 0.50000000000000011
  step_height: 0.14999999999999999
  step_duration: 405873.77189954044
  speed: 1.2319101026408704e-06
  max_abs_torque: 69.387426750330775
  min_normal_force_mg: 0.4943661878433509
  max_friction_ratio: 0.36737702122072435
  swing_clearance_mid: 0.11345811712261378
  cost_of_transport: 1.1210950098741868
  torque_cost: 2374490454.858911
  zero_dynamics_eigenvalue: 0.54331842311723177
  impact_friction_ratio: 0.49337663979299151
  liftoff_velocity: 0.095501693542735855
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.17233e+08
  max_constraint_violation: 2.83655
  feasible: false
  evaluations: 2527
  seconds: 0.940186
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0778219
  constraint.eigenvalue: -0.356682
  constraint.phase_velocity: 2.83655
  constraint.torque_q31: -0.199693
  constraint.torque_q32: -0.869423
  constraint.torque_q41: -0.381029
  constraint.torque_q42: -0.976741
  constraint.normal_force: 0.0178477
  constraint.friction+: -0.0418874
  constraint.friction-: 0.00106711
  constraint.torso: 0.000473971
  constraint.clearance: 2.1395e-08
  constraint.corner_current_back: -2.47538
  constraint.corner_target_near: -2.10527
  constraint.clearance_mid: -1.26916
  constraint.swing_descent: -35.2315
  constraint.impact_friction+: -0.00593977
  constraint.impact_friction-: -0.890851
  constraint.liftoff: -0.260412
  constraint.speed_min: 0.999987
