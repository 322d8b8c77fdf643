format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43537285898749034
  theta_minus: 0.47681702422851741
bezier:
  degree: 5
  coefficients:
    q31: [-1.32673349024033, -2.2749213633995828, -0.16378979494653853, -0.3023940551322219, 0.50500582990449905, 0.098516162524271089]
    q32: [0.098516162524271089, -0.61510503959502949, 1.0880111214926873, -1.5, -1.3170761246217353, -1.32673349024033]
    q41: [1.1461206106389699, 1.7417654434658107, 6.1542237573945259e-22, 1.1889304738830007, 0, 0.12000107154178286]
    q42: [0.12000107154178286, 0.32966026882286148, 1.8, 1.7948179130858646, 1.8, 1.1461206106389699]
properties:
  dtheta_plus: 0.75899754843473177
  step_length: 0.65000000000000013
  step_height: 0.10000000000000001
  step_duration: 1.1353886177898624
  speed: 0.5724912068127691
  max_abs_torque: 96.439162078451659
  min_normal_force_mg: 0.55359382996986772
  max_friction_ratio: 0.39921894653644452
  swing_clearance_mid: 0.21770956826470339
  cost_of_transport: 0.59881038165003875
  torque_cost: 5549.4223279423868
  zero_dynamics_eigenvalue: 0.33844251611829684
  impact_friction_ratio: 0.023002903313454288
  liftoff_velocity: 0.088015119118596663
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5549.42
  max_constraint_violation: 2.37645e-06
  feasible: true
  evaluations: 2578
  seconds: 0.419405
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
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
  constraint.periodicity: -6.79591e-08
  constraint.eigenvalue: -0.561557
  constraint.phase_velocity: -5.66899
  constraint.torque_q31: -0.845833
  constraint.torque_q32: -0.880932
  constraint.torque_q41: -0.591018
  constraint.torque_q42: -0.982802
  constraint.normal_force: -0.353594
  constraint.friction+: -0.151524
  constraint.friction-: -0.13888
  constraint.torso: 2.37645e-06
  constraint.reach: -0.4
  constraint.clearance: -1.35927e-08
  constraint.corner_current_back: -3.81775
  constraint.corner_target_near: -0.839496
  constraint.clearance_mid: -3.35419
  constraint.swing_descent: -12.8421
  constraint.impact_friction+: -0.522865
  constraint.impact_friction-: -0.476871
  constraint.liftoff: -0.0782842
  constraint.speed_min: -0.908305
