format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34616076614814195
  theta_minus: 0.15460304915378204
bezier:
  degree: 5
  coefficients:
    q31: [-0.72290929979762186, -1.2417386085568769, 0.29496804816158784, 0.22817685788398026, 0.78653696916824067, 0.20743278824914174]
    q32: [0.20743278824914174, -0.40980744567209854, 1.4999999999994991, -1.2765794483790096, -1.5, -0.72290929979762186]
    q41: [1.1460377459931188, 1.2563887829283937, 0, 0, 0, 0.28688120050343968]
    q42: [0.28688120050343968, 0.56864526923249525, 1.8, 1.8, 1.8, 1.1460377459931188]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.14999999999999999
  step_duration: 500763.81530192442
  speed: 6.9893228964432093e-07
  max_abs_torque: 82.371698113101161
  min_normal_force_mg: 0.9059851462582148
  max_friction_ratio: 0.29943062565142509
  swing_clearance_mid: 0.23166917358469447
  cost_of_transport: 1.2304771855001326
  torque_cost: 4095893783.5518742
  zero_dynamics_eigenvalue: 0.62278225690638689
  impact_friction_ratio: 0.49937554475893281
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.19882e+09
  max_constraint_violation: 41.4556
  feasible: false
  evaluations: 2093
  seconds: 0.57013
  nlopt_status: 3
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
  constraint.periodicity: -1.22783
  constraint.eigenvalue: -0.277218
  constraint.phase_velocity: 41.4556
  constraint.torque_q31: -0.869587
  constraint.torque_q32: -0.932464
  constraint.torque_q41: -0.374107
  constraint.torque_q42: -0.989333
  constraint.normal_force: -0.706096
  constraint.friction+: -0.595301
  constraint.friction-: -0.220935
  constraint.torso: -0.261959
  constraint.clearance: 0.144971
  constraint.corner_current_back: -4.54286
  constraint.corner_target_near: -3.44402
  constraint.clearance_mid: -3.63338
  constraint.swing_descent: -37.6105
  constraint.impact_friction+: -0.000558669
  constraint.impact_friction-: -0.894092
  constraint.liftoff: -0.257178
  constraint.speed_min: 0.999997
