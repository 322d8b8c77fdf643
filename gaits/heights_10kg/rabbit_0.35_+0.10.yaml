format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2977836142723338
  theta_minus: 0.17474526605581883
bezier:
  degree: 5
  coefficients:
    q31: [-1.1036197978957711, -2.0931582564966988, -0.54828240230974878, -0.45951378784131119, 0.55556965596383168, -0.20847058144283989]
    q32: [-0.20847058144283989, -1.3426379612345198, 1.3404011829775075, -1.4784182051655645, -1.4995295605975894, -1.1036197978957711]
    q41: [0.9072863593445839, 0.78865516580946471, 1.3722380120484685e-06, 0.25005584707155537, 0, 0.062045687095026669]
    q42: [0.062045687095026669, 0.17600181755612032, 1.6539999372659349, 1.8, 1.8, 0.9072863593445839]
properties:
  dtheta_plus: 0.24199916238478242
  step_length: 0.34999999999999992
  step_height: 0.10000000000000001
  step_duration: 1.4452891609358658
  speed: 0.24216607268635779
  max_abs_torque: 60.127622359920224
  min_normal_force_mg: 1.1001116528637582
  max_friction_ratio: 0.21644208110770305
  swing_clearance_mid: 0.2920127110873022
  cost_of_transport: 0.94055109372565049
  torque_cost: 8174.6342460088499
  zero_dynamics_eigenvalue: 0.62224702144313637
  impact_friction_ratio: 0.39083839299892986
  liftoff_velocity: 0.12908575061531846
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8174.61
  max_constraint_violation: 2.96519e-06
  feasible: true
  evaluations: 4932
  seconds: 1.371
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: -2.96519e-06
  constraint.eigenvalue: -0.277753
  constraint.phase_velocity: -0.464101
  constraint.torque_q31: -0.858144
  constraint.torque_q32: -0.966785
  constraint.torque_q41: -0.839318
  constraint.torque_q42: -0.993525
  constraint.normal_force: -0.900111
  constraint.friction+: -0.528049
  constraint.friction-: -0.374288
  constraint.clearance: 2.07172e-07
  constraint.corner_current_back: -4.32195
  constraint.corner_target_near: -2.96981
  constraint.clearance_mid: -4.84025
  constraint.swing_descent: -33.6484
  constraint.impact_friction+: -0.101672
  constraint.impact_friction-: -0.829718
  constraint.liftoff: -0.425344
