format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36263200891195491
  theta_minus: 0.14975602265878832
bezier:
  degree: 5
  coefficients:
    q31: [-1.0372518797197681, -2.1710977496260844, -0.56572195621067345, -0.75167390444372828, 0.82915992009863182, -0.17035610352564562]
    q32: [-0.17035610352564562, -1.4813054925658762, 1.4999999999951468, -1.5, -1.5, -1.0372518797197681]
    q41: [1.2000012, 1.411737243224898, 0, 1.260715042274966, 0, 0.49098571075324154]
    q42: [0.49098571075324154, 1.0528678295659462, 1.7999999999955312, 1.7999999999995986, 1.7999999999792895, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999992
  step_height: 0.14999999999999999
  step_duration: 512388.03157074202
  speed: 6.8307606430045536e-07
  max_abs_torque: 166.24574392174824
  min_normal_force_mg: 0.68244843551124668
  max_friction_ratio: 1.070379111508118
  swing_clearance_mid: 0.27579235193652729
  cost_of_transport: 1.8921017378921963
  torque_cost: 11885405453.279884
  zero_dynamics_eigenvalue: 0.50085441264789732
  impact_friction_ratio: 0.50000157151200086
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 20404.7
  max_constraint_violation: 0.587672
  feasible: false
  evaluations: 1257
  seconds: 0.355181
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: -0.587672
  constraint.eigenvalue: -0.399146
  constraint.phase_velocity: 0.401167
  constraint.torque_q31: -0.13128
  constraint.torque_q32: -0.6586
  constraint.torque_q41: -0.650048
  constraint.torque_q42: -0.971595
  constraint.normal_force: -0.558586
  constraint.friction+: 0.0279067
  constraint.friction-: 0.130631
  constraint.torso: 3.75596e-05
  constraint.clearance: 0.0207244
  constraint.corner_current_back: -4.32325
  constraint.corner_target_near: -2.98566
  constraint.clearance_mid: -4.51585
  constraint.swing_descent: -40.4229
  constraint.impact_friction+: 1.4056e-06
  constraint.impact_friction-: -0.894428
  constraint.liftoff: -0.339178
  constraint.speed_min: 0.160245
