format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5961131909970192
  theta_minus: 0.19277789993740913
bezier:
  degree: 5
  coefficients:
    q31: [-1.3420573954183808, -2.4889913257705798, -0.21243707257563721, -0.555907344951031, 0.48109300689104489, -0.094223574361075313]
    q32: [-0.094223574361075313, -1.1299861749297215, 1.2366368677894948, -1.4435867299791969, -1.4999999989656783, -1.3420573954183808]
    q41: [0.97526341649738446, 1.3282620577524371, 3.3623909906355109e-10, 0.12000845619103687, 0, 0.057377956251630308]
    q42: [0.057377956251630308, 0.19371433479860115, 1.8, 1.8, 1.8, 0.97526341649738446]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 788891.09093442711
  speed: 6.971811525321386e-07
  max_abs_torque: 64.200837003735501
  min_normal_force_mg: 0.80253501716723585
  max_friction_ratio: 0.36779938375975862
  swing_clearance_mid: 0.24748177188932555
  cost_of_transport: 0.60685625150647449
  torque_cost: 2459539258.7879038
  zero_dynamics_eigenvalue: 0.42544740990334612
  impact_friction_ratio: 0.059609747835984939
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.31004e+08
  max_constraint_violation: 7.08838
  feasible: false
  evaluations: 1320
  seconds: 0.238475
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -0.811781
  constraint.eigenvalue: -0.474553
  constraint.phase_velocity: 7.08838
  constraint.torque_q31: 0.178689
  constraint.torque_q32: -0.751027
  constraint.torque_q41: -0.559641
  constraint.torque_q42: -0.971398
  constraint.normal_force: -0.352059
  constraint.friction+: -0.0841732
  constraint.friction-: 0.060838
  constraint.torso: 0.0992091
  constraint.reach: -0.4
  constraint.clearance: 0.205153
  constraint.corner_current_back: -4.51615
  constraint.corner_target_near: -1.27593
  constraint.clearance_mid: -3.94964
  constraint.swing_descent: -19.9963
  constraint.impact_friction+: -0.558618
  constraint.impact_friction-: -0.43961
  constraint.liftoff: -0.150148
  constraint.speed_min: 0.999992
