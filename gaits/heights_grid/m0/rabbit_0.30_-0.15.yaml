format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.084657043956865088
  theta_minus: 0.34612477245072121
bezier:
  degree: 5
  coefficients:
    q31: [-0.012648035344724307, 0.1912405378541753, 0.066576943490708293, 0.2010706679078122, 0.032865219862788092, -0.047378553883775321]
    q32: [-0.047378553883775321, -0.16156385053217409, -0.66146079528396007, -0.44321433476530447, -0.22354280977028959, -0.012648035344724307]
    q41: [0.15232743578993721, -0.11784432956958577, 1.6737486843030732e-18, 0.32096546493520539, 0.77187229472600338, 1.0833521056832118]
    q42: [1.0833521056832118, 1.4162944216052327, 1.8, 1.8, 0.88802054180212997, 0.15232743578993721]
properties:
  dtheta_plus: 0.58815675822185132
  step_length: 0.29999999999999993
  step_height: -0.14999999999999999
  step_duration: 0.63237319543576709
  speed: 0.47440340951401416
  max_abs_torque: 12.565405345754142
  min_normal_force_mg: 0.1994814280561259
  max_friction_ratio: 0.19284192778265269
  swing_clearance_mid: 0.22626427681005415
  cost_of_transport: 0.30238662893825741
  torque_cost: 191.42631014279789
  zero_dynamics_eigenvalue: 0.26148648109712941
  impact_friction_ratio: 0.15315091119139373
  liftoff_velocity: 0.64709363048460755
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 191.426
  max_constraint_violation: 3.96426e-06
  feasible: true
  evaluations: 3385
  seconds: 0.57506
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: -8.8909e-08
  constraint.eigenvalue: -0.638514
  constraint.phase_velocity: -3.62452
  constraint.torque_q31: -0.997935
  constraint.torque_q32: -0.995727
  constraint.torque_q41: -0.994525
  constraint.torque_q42: -0.992983
  constraint.normal_force: 3.96426e-06
  constraint.friction+: -0.0794104
  constraint.friction-: -0.107838
  constraint.torso: -0.743982
  constraint.reach: -0.4
  constraint.clearance: -8.56174e-07
  constraint.corner_previous_front: -0.234055
  constraint.corner_current_front: -2.81305
  constraint.clearance_mid: -3.52529
  constraint.swing_descent: -9.78349
  constraint.impact_friction+: -0.645623
  constraint.impact_friction-: -0.342852
  constraint.liftoff: -0.392453
  constraint.speed_min: -0.581345
