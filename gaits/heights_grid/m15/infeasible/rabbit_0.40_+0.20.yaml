format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53697225297586171
  theta_minus: 0.055634898860449825
bezier:
  degree: 5
  coefficients:
    q31: [-1.2400664041722889, -1.9727268820932133, -0.45172828241074936, 0.20997639567511289, 0.34145370963019295, -0.18988476984412123]
    q32: [-0.18988476984412123, -0.94180233268748448, 1.4999998755706572, -1.25034530800411, -1.4999998883111176, -1.2400664041722889]
    q41: [1.0354819964778661, 1.183228811410681, 0, 0, 0, 0.12033303149415407]
    q42: [0.12033303149415407, 0.28402596799282898, 1.8, 1.8, 1.8, 1.0354819964778661]
properties:
  dtheta_plus: 0
  step_length: 0.39999999999999997
  step_height: 0.20000000000000001
  step_duration: 592607.15183631156
  speed: 6.7498341651888633e-07
  max_abs_torque: 137.084474472745
  min_normal_force_mg: 0.48625719390074512
  max_friction_ratio: 1.0603154170352092
  swing_clearance_mid: 0.2342297897009244
  cost_of_transport: 1.7553255228645246
  torque_cost: 10325029022.663679
  zero_dynamics_eigenvalue: 0.52773484764861567
  impact_friction_ratio: 0.064947500639165559
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9.13604e+09
  max_constraint_violation: 202.469
  feasible: false
  evaluations: 766
  seconds: 0.165144
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.2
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
  constraint.periodicity: -1.44491
  constraint.eigenvalue: -0.372265
  constraint.phase_velocity: 202.469
  constraint.torque_q31: -0.193242
  constraint.torque_q32: -0.56939
  constraint.torque_q41: -0.569846
  constraint.torque_q42: -0.981426
  constraint.normal_force: -0.293341
  constraint.friction+: -0.467826
  constraint.friction-: 0.34773
  constraint.torso: -0.21405
  constraint.reach: -0.149625
  constraint.clearance: 0.272918
  constraint.corner_current_back: -4.61142
  constraint.corner_target_near: -2.07406
  constraint.clearance_mid: -3.6846
  constraint.swing_descent: -24.6827
  constraint.impact_friction+: -0.434138
  constraint.impact_friction-: -0.56376
  constraint.liftoff: -0.181119
  constraint.speed_min: 0.999997
