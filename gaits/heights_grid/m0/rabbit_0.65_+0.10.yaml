format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43307693722984242
  theta_minus: 0.47834838049812906
bezier:
  degree: 5
  coefficients:
    q31: [-1.2947129843904508, -2.239667231869809, -0.4235538495460196, 0.75656265241867715, 0.54940382346615535, 0.157577869209715]
    q32: [0.157577869209715, -0.51275143360943587, 1.0213532078798213, -0.97349551124238265, -1.191262375719917, -1.2947129843904508]
    q41: [1.1477461189971137, 1.7430787727785213, 4.7840420860922883e-18, 0, 1.3552527156068805e-20, 0.066015047252724973]
    q42: [0.066015047252724973, 0.19529948008007439, 1.6541656859904754, 1.8, 1.8, 1.1477461189971137]
properties:
  dtheta_plus: 0.7781598164746254
  step_length: 0.64999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.3120703196328447
  speed: 0.49540027716036494
  max_abs_torque: 103.43926643225356
  min_normal_force_mg: 0.61843189964739098
  max_friction_ratio: 0.43059185661996319
  swing_clearance_mid: 0.25721762895420597
  cost_of_transport: 0.57820040265226003
  torque_cost: 4898.9161050251223
  zero_dynamics_eigenvalue: 0.35940892214712011
  impact_friction_ratio: 0.10799748427067413
  liftoff_velocity: 0.076699960943202972
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4898.9
  max_constraint_violation: 8.88579e-06
  feasible: true
  evaluations: 5678
  seconds: 1.38147
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -8.88579e-06
  constraint.eigenvalue: -0.540591
  constraint.phase_velocity: -2.44523
  constraint.torque_q31: -0.852821
  constraint.torque_q32: -0.849864
  constraint.torque_q41: -0.531558
  constraint.torque_q42: -0.979493
  constraint.normal_force: -0.418431
  constraint.friction+: -0.132083
  constraint.friction-: -0.0976527
  constraint.torso: 8.59428e-06
  constraint.clearance: 1.41195e-06
  constraint.corner_current_back: -4.3095
  constraint.corner_target_near: -0.473316
  constraint.clearance_mid: -4.14435
  constraint.swing_descent: -11.5009
  constraint.impact_friction+: -0.604483
  constraint.impact_friction-: -0.389736
  constraint.liftoff: -0.0678312
  constraint.speed_min: -0.651487
