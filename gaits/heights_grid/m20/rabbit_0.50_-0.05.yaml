format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22071159797145001
  theta_minus: 0.42014321601042393
bezier:
  degree: 5
  coefficients:
    q31: [-0.25348274576846247, 0.0068049810664821964, 0.052364348479507453, 0.058550995224364202, 0.24637744995857561, 0.38778210527250706]
    q32: [0.38778210527250706, 0.36950603217868444, -0.18286738310964532, -0.90338375048134734, -0.68948322769788684, -0.25348274576846247]
    q41: [0.152779253986987, -0.047039310532150908, 0, 0, 1.9126003949002102e-17, 0.15195917986879587]
    q42: [0.15195917986879587, 0.45563092043179282, 1.8, 1.8, 1.1992389208408591, 0.152779253986987]
properties:
  dtheta_plus: 1.1831537405140924
  step_length: 0.5
  step_height: -0.050000000000000003
  step_duration: 0.70209961368063112
  speed: 0.7121496583352892
  max_abs_torque: 23.111434543778117
  min_normal_force_mg: 0.62646930664279099
  max_friction_ratio: 0.50001316172561994
  swing_clearance_mid: 0.21578781851714102
  cost_of_transport: 0.15805213443315827
  torque_cost: 89.162673257303112
  zero_dynamics_eigenvalue: 0.50741972976958938
  impact_friction_ratio: 0.32214953575939093
  liftoff_velocity: 0.64367771956297581
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.1627
  max_constraint_violation: 8.17633e-06
  feasible: true
  evaluations: 2618
  seconds: 0.416283
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: 5.6561e-07
  constraint.eigenvalue: -0.39258
  constraint.phase_velocity: -9.26448
  constraint.torque_q31: -0.998105
  constraint.torque_q32: -0.996169
  constraint.torque_q41: -0.99907
  constraint.torque_q42: -0.976261
  constraint.normal_force: -0.42647
  constraint.friction+: 8.17633e-06
  constraint.friction-: -0.375973
  constraint.torso: -0.915257
  constraint.clearance: 9.76014e-07
  constraint.corner_previous_front: -0.565905
  constraint.corner_current_front: -3.22395
  constraint.clearance_mid: -3.31576
  constraint.swing_descent: -2.61028
  constraint.impact_friction+: -0.782545
  constraint.impact_friction-: -0.169283
  constraint.liftoff: -0.331234
  constraint.speed_min: -1.37383
