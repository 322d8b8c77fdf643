format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12945018170743397
  theta_minus: 0.64678820533594195
bezier:
  degree: 5
  coefficients:
    q31: [-0.088085357014752272, 0.14745264303082101, -0.018468691509819092, 0.32258797408844697, 0.30181379116280688, 0.36475062784335699]
    q32: [0.36475062784335699, 0.26881041261108934, -0.65445738153798971, -0.48969137445233119, -0.43507074068243079, -0.088085357014752272]
    q41: [0.12197631098517696, -0.10432934435972181, 0, 0.18302666091389169, 0.54047560266174977, 0.76878111535571025]
    q42: [0.76878111535571025, 1.1027242154463766, 1.8, 1.8, 1.2627524865698263, 0.12197631098517696]
properties:
  dtheta_plus: 1.0279252892465971
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.62872128915880909
  speed: 0.87479143697498563
  max_abs_torque: 39.759262077087392
  min_normal_force_mg: 0.19912942913147616
  max_friction_ratio: 0.33873055493954707
  swing_clearance_mid: 0.23641995531480053
  cost_of_transport: 0.26839466186858896
  torque_cost: 218.95661606176063
  zero_dynamics_eigenvalue: 0.25898719701547163
  impact_friction_ratio: 0.2058008666671218
  liftoff_velocity: 0.71429375820620167
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 218.956
  max_constraint_violation: 7.13714e-06
  feasible: true
  evaluations: 674
  seconds: 0.114142
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -7.13714e-06
  constraint.eigenvalue: -0.641013
  constraint.phase_velocity: -14.5507
  constraint.torque_q31: -0.994486
  constraint.torque_q32: -0.985023
  constraint.torque_q41: -0.991246
  constraint.torque_q42: -0.929742
  constraint.normal_force: 5.01876e-06
  constraint.friction+: -0.0724848
  constraint.friction-: -0.106951
  constraint.torso: -0.829412
  constraint.reach: -0.4
  constraint.clearance: -3.79619e-08
  constraint.corner_previous_front: -0.00249412
  constraint.corner_current_front: -3.93364
  constraint.clearance_mid: -3.7284
  constraint.swing_descent: -5.37768
  constraint.impact_friction+: -0.691313
  constraint.impact_friction-: -0.28816
  constraint.liftoff: -0.257382
  constraint.speed_min: -1.91599
