format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50198145199625555
  theta_minus: 0.22993829590280288
bezier:
  degree: 5
  coefficients:
    q31: [-1.4432497431722942, -2.3027803855326434, 0.21447530816266971, -0.47316995470113121, -0.26797644083289635, -0.12978311799977701]
    q32: [-0.12978311799977701, -0.063007458260513738, 1.0716622414342452, -1.499999999999819, -1.5, -1.4432497431722942]
    q41: [1.2, 1.3557544399998012, 0, 0, 1.8, 0.036906245453082208]
    q42: [0.036906245453082208, -1.7113670311637164, 1.8, 1.8, 1.7741822062761217, 1.2]
properties:
  dtheta_plus: 0.11089371718767786
  step_length: 0.49999999999999983
  step_height: 0.20000000000000001
  step_duration: 724600.67137038137
  speed: 6.9003524252108186e-07
  max_abs_torque: 52.727419786987141
  min_normal_force_mg: 0.51134613101212545
  max_friction_ratio: 0.51612557494923805
  swing_clearance_mid: 0.12624202359800629
  cost_of_transport: 0.92333715098987923
  torque_cost: 3586925447.2452121
  zero_dynamics_eigenvalue: 0.50358456321589928
  impact_friction_ratio: 0.24128274822317966
  liftoff_velocity: 0.019016874633491648
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.61763e+09
  max_constraint_violation: 22.4887
  feasible: false
  evaluations: 599
  seconds: 0.1582
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -0.480546
  constraint.eigenvalue: -0.396415
  constraint.phase_velocity: 22.4887
  constraint.torque_q31: -0.730763
  constraint.torque_q32: -0.911733
  constraint.torque_q41: -0.753772
  constraint.torque_q42: -0.98617
  constraint.normal_force: -0.13632
  constraint.friction+: -0.300759
  constraint.friction-: 0.00646061
  constraint.torso: 0.000396464
  constraint.clearance: 0.102244
  constraint.corner_current_back: -3.01165
  constraint.corner_target_near: -1.33217
  constraint.clearance_mid: -1.52484
  constraint.swing_descent: -22.0345
  constraint.impact_friction+: -0.2515
  constraint.impact_friction-: -0.720604
  constraint.liftoff: -0.170907
  constraint.speed_min: 0.999996
