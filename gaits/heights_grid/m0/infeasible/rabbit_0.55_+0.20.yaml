format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57628714732541819
  theta_minus: 0.21712750594602281
bezier:
  degree: 5
  coefficients:
    q31: [-1.1984062832305651, -2.3818261072761402, -0.77642678743372828, 0.65430782443931168, 0.82570528849068148, 0.10486159268619918]
    q32: [0.10486159268619918, -1.0298544152624332, 0.1903669054712733, -1.0829996318914084, -1.499999999645762, -1.1984062832305651]
    q41: [1.0458524259178863, 1.2738636924239233, 0, 0, 0, 0.026145980627239329]
    q42: [0.026145980627239329, 0.12177978026150378, 1.8, 1.6246966586209739, 1.7999999998125344, 1.0458524259178863]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000016
  step_height: 0.20000000000000001
  step_duration: 793414.65327143855
  speed: 6.932062544247431e-07
  max_abs_torque: 118.51697327805087
  min_normal_force_mg: 0.52485154255826028
  max_friction_ratio: 1.0222635940314517
  swing_clearance_mid: 0.17103094473634078
  cost_of_transport: 1.2599848671162208
  torque_cost: 7085730163.1354361
  zero_dynamics_eigenvalue: 0.42907960059692257
  impact_friction_ratio: 0.11493685220867726
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 16478.9
  max_constraint_violation: 0.722009
  feasible: false
  evaluations: 4232
  seconds: 1.09075
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.2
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
  constraint.periodicity: -0.722009
  constraint.eigenvalue: -0.47092
  constraint.phase_velocity: 0.593906
  constraint.torque_q31: 0.439727
  constraint.torque_q32: -0.532951
  constraint.torque_q41: -0.787133
  constraint.torque_q42: -0.972473
  constraint.normal_force: -0.252058
  constraint.friction+: 0.0839386
  constraint.friction-: 0.297322
  constraint.torso: 0.064392
  constraint.clearance: 0.180908
  constraint.corner_current_back: -3.68839
  constraint.corner_target_near: -4.05309
  constraint.clearance_mid: -2.42062
  constraint.swing_descent: -27.5179
  constraint.impact_friction+: -0.382545
  constraint.impact_friction-: -0.610915
  constraint.liftoff: -0.220646
  constraint.speed_min: -0.064219
