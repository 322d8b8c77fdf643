format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.081505998212312608
  theta_minus: 0.34859012951083979
bezier:
  degree: 5
  coefficients:
    q31: [-0.010212613268444581, 0.15755017515789987, -0.17371575276415621, 0.24866420726414989, 0.040802536850457684, -0.068727009016138318]
    q32: [-0.068727009016138318, -0.26923504936557074, -1.2101621134335683, -0.40930342955533272, -0.20884252659794908, -0.010212613268444581]
    q41: [0.094719341716061181, -0.11618883284545879, 0, 0.15523084541071064, 0.70704895213740748, 1.0719403886577534]
    q42: [1.0719403886577534, 1.5583889164464004, 1.8, 1.6032337510860015, 0.79195788140069268, 0.094719341716061181]
properties:
  dtheta_plus: 0.48274026418566951
  step_length: 0.29999999999999999
  step_height: -0.14999999999999999
  step_duration: 0.74815888060327596
  speed: 0.40098434674476602
  max_abs_torque: 19.20818445297661
  min_normal_force_mg: 0.19910016342232945
  max_friction_ratio: 0.19961621218308231
  swing_clearance_mid: 0.20164285968578316
  cost_of_transport: 0.33706127941546182
  torque_cost: 286.61923897048888
  zero_dynamics_eigenvalue: 0.23239339524554811
  impact_friction_ratio: 0.11703018677119721
  liftoff_velocity: 0.66543717897815635
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 286.619
  max_constraint_violation: 3.9421e-06
  feasible: true
  evaluations: 5716
  seconds: 0.934167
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
  constraint.periodicity: 3.09457e-07
  constraint.eigenvalue: -0.667607
  constraint.phase_velocity: -1.16146
  constraint.torque_q31: -0.993392
  constraint.torque_q32: -0.987155
  constraint.torque_q41: -0.983602
  constraint.torque_q42: -0.994352
  constraint.normal_force: 3.9421e-06
  constraint.friction+: -0.0972595
  constraint.friction-: -0.0852968
  constraint.torso: -0.796179
  constraint.reach: -0.4
  constraint.clearance: -2.42751e-08
  constraint.corner_previous_front: -0.144995
  constraint.corner_current_front: -3.55285
  constraint.clearance_mid: -3.03286
  constraint.swing_descent: -9.98786
  constraint.impact_friction+: -0.612848
  constraint.impact_friction-: -0.380374
  constraint.liftoff: -0.435516
  constraint.speed_min: -0.336614
