format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46087512588341878
  theta_minus: 0.35597094509742838
bezier:
  degree: 5
  coefficients:
    q31: [-1.3178061697470533, -1.6915547689722434, -0.90676474339354585, 0.24927465177827959, -0.52332552743454686, -0.12784080860629848]
    q32: [-0.12784080860629848, 0.22219756671073759, 0.71733631720537261, -1.4999999999999998, -1.5, -1.3178061697470533]
    q41: [0.88087908247913482, 1.2490308890725852, 1.9344157284567447e-16, 0, 1.050027925657822, 0.13464050215931925]
    q42: [0.13464050215931925, -0.95035030203627147, 1.8, 1.8, 1.6784384903977403, 0.88087908247913482]
properties:
  dtheta_plus: 0.9360810981937735
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.2278419543364112
  speed: 0.48866224018568477
  max_abs_torque: 133.63140164673428
  min_normal_force_mg: 0.51520784552127841
  max_friction_ratio: 0.43109591295440242
  swing_clearance_mid: 0.21692100127364922
  cost_of_transport: 0.65075187017261527
  torque_cost: 8237.06230933185
  zero_dynamics_eigenvalue: 0.55262314496055631
  impact_friction_ratio: 0.35447110815490535
  liftoff_velocity: 0.078214759215952084
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8237.06
  max_constraint_violation: 1.96217e-06
  feasible: true
  evaluations: 1583
  seconds: 0.284756
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -1.96217e-06
  constraint.eigenvalue: -0.347377
  constraint.phase_velocity: -3.54308
  constraint.torque_q31: -0.627282
  constraint.torque_q32: -0.727131
  constraint.torque_q41: -0.206336
  constraint.torque_q42: -0.918934
  constraint.normal_force: -0.315206
  constraint.friction+: -0.204174
  constraint.friction-: -0.175999
  constraint.torso: 1.71648e-08
  constraint.clearance: -2.71269e-08
  constraint.corner_current_back: -3.56415
  constraint.corner_target_near: -2.21383e-08
  constraint.clearance_mid: -3.33842
  constraint.swing_descent: -8.00244
  constraint.impact_friction+: -0.805371
  constraint.impact_friction-: -0.137166
  constraint.liftoff: -0.0687343
  constraint.speed_min: -0.628901
