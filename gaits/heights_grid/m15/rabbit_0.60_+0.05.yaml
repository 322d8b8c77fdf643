format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4386419562686914
  theta_minus: 0.34464408749416714
bezier:
  degree: 5
  coefficients:
    q31: [-1.1970440845483266, -1.6119174087658714, -0.60420833923536743, 0.44887952438428413, -0.28505371877894903, -0.18428729134043387]
    q32: [-0.18428729134043387, -0.37188156604529649, -0.11026711750023284, -0.58435612980045892, -1.4999999999999984, -1.1970440845483266]
    q41: [0.48718511974908879, 1.0675663250685525, 4.3722307779881961e-18, 1.3580962644999355e-17, 8.8233809904578939e-17, 0.02824362085902057]
    q42: [0.02824362085902057, 0.16763257516469054, 1.7999999999999989, 1.7786360764647509, 1.0599366233060206, 0.48718511974908879]
properties:
  dtheta_plus: 0.86614385716110154
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.3409528181712271
  speed: 0.44744303592893864
  max_abs_torque: 80.448954922751597
  min_normal_force_mg: 0.89048909596763282
  max_friction_ratio: 0.49999968048029553
  swing_clearance_mid: 0.20574265298896247
  cost_of_transport: 0.3666347795500729
  torque_cost: 3101.6025821145668
  zero_dynamics_eigenvalue: 0.47238218291918244
  impact_friction_ratio: 0.31913990376301582
  liftoff_velocity: 0.25364669600988277
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3101.59
  max_constraint_violation: 4.22789e-06
  feasible: true
  evaluations: 631
  seconds: 0.0999657
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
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
  constraint.periodicity: -4.22789e-06
  constraint.eigenvalue: -0.427618
  constraint.phase_velocity: -1.42244
  constraint.torque_q31: -0.712349
  constraint.torque_q32: -0.836693
  constraint.torque_q41: -0.943382
  constraint.torque_q42: -0.98979
  constraint.normal_force: -0.690488
  constraint.friction+: 2.66365e-07
  constraint.friction-: -0.288889
  constraint.torso: 2.63576e-07
  constraint.reach: -0.4
  constraint.clearance: -1.49734e-07
  constraint.corner_current_back: -3.12735
  constraint.corner_target_near: -2.10731e-07
  constraint.clearance_mid: -3.11485
  constraint.swing_descent: -6.13369
  constraint.impact_friction+: -0.780363
  constraint.impact_friction-: -0.172298
  constraint.liftoff: -0.172468
  constraint.speed_min: -0.49153
