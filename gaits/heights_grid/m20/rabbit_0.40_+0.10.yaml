format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3190564067604561
  theta_minus: 0.22360643417078235
bezier:
  degree: 5
  coefficients:
    q31: [-1.0718591452407642, -1.7272204765697032, -0.64524151689086207, 0.072932858470761613, 0.29648600176083528, -0.15400138139674491]
    q32: [-0.15400138139674491, -0.89081736921736043, 1.5, -1.5, -1.4999970000014999, -1.0718591452407642]
    q41: [0.94501957135317571, 1.0735965529482683, 0, 0, 2.8852059765849605e-21, 0.19462972552761407]
    q42: [0.19462972552761407, 0.46737946315921819, 1.8, 1.6122468638517218, 1.8, 0.94501957135317571]
properties:
  dtheta_plus: 0.37049323162797049
  step_length: 0.39999999999999986
  step_height: 0.10000000000000001
  step_duration: 1.3333327548757745
  speed: 0.30000013015300708
  max_abs_torque: 102.02245681791794
  min_normal_force_mg: 1.3249470099766598
  max_friction_ratio: 0.2897473415044507
  swing_clearance_mid: 0.3046702447626074
  cost_of_transport: 0.8402637041533545
  torque_cost: 10353.268487752724
  zero_dynamics_eigenvalue: 0.5744242659101878
  impact_friction_ratio: 0.2517253539537343
  liftoff_velocity: 0.10196387889329162
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10353.3
  max_constraint_violation: 3.80935e-06
  feasible: true
  evaluations: 4062
  seconds: 0.704766
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 2.65903e-07
  constraint.eigenvalue: -0.325576
  constraint.phase_velocity: -1.88686
  constraint.torque_q31: -0.79767
  constraint.torque_q32: -0.878936
  constraint.torque_q41: -0.537397
  constraint.torque_q42: -0.98248
  constraint.normal_force: -1.12495
  constraint.friction+: -0.527897
  constraint.friction-: -0.391792
  constraint.torso: -2.96155e-07
  constraint.clearance: 3.19403e-07
  constraint.corner_current_back: -4.26544
  constraint.corner_target_near: -2.61925
  constraint.clearance_mid: -5.0934
  constraint.swing_descent: -24.5813
  constraint.impact_friction+: -0.240764
  constraint.impact_friction-: -0.728984
  constraint.liftoff: -0.208584
  constraint.speed_min: 3.80935e-06
