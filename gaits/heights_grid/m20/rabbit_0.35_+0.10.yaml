format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29588081899353064
  theta_minus: 0.18497922697574887
bezier:
  degree: 5
  coefficients:
    q31: [-1.1079239006259129, -1.7979911378465547, -0.50298162603851693, -0.19884443404269372, 0.16361049417284551, -0.31376046222518561]
    q32: [-0.31376046222518561, -1.1497747941053975, 1.5, -1.5, -1.4999970000014999, -1.1079239006259129]
    q41: [0.98978923858716961, 1.2188691381076855, 2.5683627147526488e-19, 0.0073526505844717085, 0, 0.36318245372427377]
    q42: [0.36318245372427377, 0.89343039898590026, 1.8, 1.7974808265327638, 1.8, 0.98978923858716961]
properties:
  dtheta_plus: 0.30145835846492225
  step_length: 0.35000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.1666649147679602
  speed: 0.30000045048891533
  max_abs_torque: 102.10977026062943
  min_normal_force_mg: 1.2315002982529002
  max_friction_ratio: 0.24388522239061722
  swing_clearance_mid: 0.35753835899513964
  cost_of_transport: 1.117760981782806
  torque_cost: 13515.878280885829
  zero_dynamics_eigenvalue: 0.5354363078292419
  impact_friction_ratio: 0.25967341051797316
  liftoff_velocity: 0.095144862813213563
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13515.9
  max_constraint_violation: 1.1556e-06
  feasible: true
  evaluations: 3185
  seconds: 0.559409
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 3.77191e-07
  constraint.eigenvalue: -0.364564
  constraint.phase_velocity: -1.27193
  constraint.torque_q31: -0.764593
  constraint.torque_q32: -0.922422
  constraint.torque_q41: -0.536604
  constraint.torque_q42: -0.9876
  constraint.normal_force: -1.0315
  constraint.friction+: -0.536535
  constraint.friction-: -0.48197
  constraint.torso: -2.8857e-07
  constraint.reach: -1.0621e-05
  constraint.clearance: 3.47166e-07
  constraint.corner_current_back: -4.76753
  constraint.corner_target_near: -2.15983
  constraint.clearance_mid: -6.15077
  constraint.swing_descent: -26.5259
  constraint.impact_friction+: -0.232612
  constraint.impact_friction-: -0.735287
  constraint.liftoff: -0.211983
  constraint.speed_min: 1.1556e-06
