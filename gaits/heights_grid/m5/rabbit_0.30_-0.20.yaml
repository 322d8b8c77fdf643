format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.028141391286371227
  theta_minus: 0.43376733430762854
bezier:
  degree: 5
  coefficients:
    q31: [0.27671425626295204, 0.3444014435715656, 0.40003599221592279, 0.61327436129877055, 0.38658792401766101, 0.17614939917304956]
    q32: [0.17614939917304956, -0.065990155702572384, 0.39192823685307043, 0.16921745019362447, 0.27050180381280703, 0.27671425626295204]
    q41: [0.075052834632195239, -0.12299214027002058, 2.5833626011855323e-21, 0.32047460632512159, 0.81451762396958383, 1.2]
    q42: [1.2, 1.5995799506981672, 0.29706297571365148, 1.8, 0.81511300771519013, 0.075052834632195239]
properties:
  dtheta_plus: 0.50797519403051228
  step_length: 0.29999999999999999
  step_height: -0.20000000000000001
  step_duration: 0.53924224385896136
  speed: 0.55633623555365386
  max_abs_torque: 22.548273980784575
  min_normal_force_mg: 0.19986017956026073
  max_friction_ratio: 0.49406883849316663
  swing_clearance_mid: 0.14189850811219029
  cost_of_transport: 0.43552826435093972
  torque_cost: 662.65800509578378
  zero_dynamics_eigenvalue: 0.29069554177283424
  impact_friction_ratio: 0.13883888163631444
  liftoff_velocity: 0.60220618337891219
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 662.658
  max_constraint_violation: 9.9814e-07
  feasible: true
  evaluations: 4573
  seconds: 0.76995
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.2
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
  constraint.periodicity: 1.69945e-07
  constraint.eigenvalue: -0.609304
  constraint.phase_velocity: -5.45097
  constraint.torque_q31: -0.977403
  constraint.torque_q32: -0.981647
  constraint.torque_q41: -0.981966
  constraint.torque_q42: -0.977988
  constraint.normal_force: 9.9814e-07
  constraint.friction+: -0.136163
  constraint.friction-: -0.00118627
  constraint.torso: -0.294846
  constraint.reach: -0.4
  constraint.clearance: 2.18797e-10
  constraint.corner_previous_front: 4.50794e-07
  constraint.corner_current_front: -0.384442
  constraint.clearance_mid: -1.83797
  constraint.swing_descent: -10.9105
  constraint.impact_friction+: -0.632769
  constraint.impact_friction-: -0.35773
  constraint.liftoff: -0.376529
  constraint.speed_min: -0.854454
