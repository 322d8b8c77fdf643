format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56239762375928126
  theta_minus: 0.31589800196725204
bezier:
  degree: 5
  coefficients:
    q31: [-1.3076163522475321, -2.1888822113069466, -1.0592252465359902, 1.0961037193207024, 0.14141267011012834, 0.10107849472031943]
    q32: [0.10107849472031943, 0.010083321044652663, 0.4530318357614227, -1.5, -1.5, -1.3076163522475321]
    q41: [1.2000012, 1.3865599747090975, 1.4162755170021857e-11, 6.6451930763600231e-12, 1.7999999999999288, 0.13920275751736338]
    q42: [0.13920275751736338, -1.338264627189971, 1.7999999999957383, 1.4755182036059922, 0.93744892642011213, 1.2000012]
properties:
  dtheta_plus: 0.41385313845061039
  step_length: 0.59999999999999987
  step_height: 0.20000000000000001
  step_duration: 797785.61477115331
  speed: 7.5208174839315864e-07
  max_abs_torque: 185.41001615550513
  min_normal_force_mg: 0.706537457218401
  max_friction_ratio: 1.1740790709477733
  swing_clearance_mid: 0.070860721931881254
  cost_of_transport: 1.9677155654536298
  torque_cost: 18454487448.54509
  zero_dynamics_eigenvalue: 0.55396923605322557
  impact_friction_ratio: 0.50000124205551999
  liftoff_velocity: 0.047906131437902774
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 20221.5
  max_constraint_violation: 0.3352
  feasible: false
  evaluations: 5274
  seconds: 1.5018
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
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
  constraint.periodicity: -0.3352
  constraint.eigenvalue: -0.346031
  constraint.phase_velocity: -0.65803
  constraint.torque_q31: 3.28142e-06
  constraint.torque_q32: -0.674297
  constraint.torque_q41: -0.490929
  constraint.torque_q42: -0.958509
  constraint.normal_force: -0.2009
  constraint.friction+: -0.0779502
  constraint.friction-: 0.105655
  constraint.torso: 0.0197014
  constraint.clearance: 0.0847422
  constraint.corner_current_back: -0.926353
  constraint.corner_target_near: -3.37798
  constraint.clearance_mid: -0.417214
  constraint.swing_descent: -23.5828
  constraint.impact_friction+: 1.11093e-06
  constraint.impact_friction-: -0.894428
  constraint.liftoff: -0.129296
  constraint.speed_min: -0.312397
