format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28461059636800656
  theta_minus: 0.1994696937897287
bezier:
  degree: 5
  coefficients:
    q31: [-1.0981823214289201, -1.8317185815045489, -0.56093847648283834, 0.10451308326186486, 0.26313979158106404, -0.30664293048636981]
    q32: [-0.30664293048636981, -1.2127492760823353, 0.60047043057966532, -1.4999999999999978, -1.3314644873308477, -1.0981823214289201]
    q41: [1.0384579512483754, 1.2698438630680364, 1.4314856808597676e-19, 7.7916697345439129e-16, 2.0000000000044011e-06, 0.42353974967874514]
    q42: [0.42353974967874514, 1.0071733070394724, 1.8, 1.8, 1.8, 1.0384579512483754]
properties:
  dtheta_plus: 0.34119661628610909
  step_length: 0.34999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.1666499634048988
  speed: 0.30000429518594912
  max_abs_torque: 73.874899662385445
  min_normal_force_mg: 0.68259698846037786
  max_friction_ratio: 0.26531788886875163
  swing_clearance_mid: 0.27210319050583959
  cost_of_transport: 0.7799754594134064
  torque_cost: 5675.2497206713815
  zero_dynamics_eigenvalue: 0.4769887096352089
  impact_friction_ratio: 0.2499523341371766
  liftoff_velocity: 0.13551930637754714
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5675.19
  max_constraint_violation: 3.91611e-06
  feasible: true
  evaluations: 4097
  seconds: 1.0067
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 1.75914e-06
  constraint.eigenvalue: -0.423011
  constraint.phase_velocity: -1.90598
  constraint.torque_q31: -0.895859
  constraint.torque_q32: -0.94307
  constraint.torque_q41: -0.757445
  constraint.torque_q42: -0.989917
  constraint.normal_force: -0.482597
  constraint.friction+: -0.338086
  constraint.friction-: -0.286124
  constraint.torso: 3.17129e-07
  constraint.contact_pull: -8.91533e-06
  constraint.reach: 3.33477e-06
  constraint.clearance: 4.31443e-07
  constraint.corner_current_back: -4.81734
  constraint.corner_target_near: -2.57111
  constraint.clearance_mid: -4.44206
  constraint.swing_descent: -25.3303
  constraint.touchdown_forward: -9.84062
  constraint.impact_friction+: -0.242585
  constraint.impact_friction-: -0.727569
  constraint.liftoff: -0.271137
  constraint.speed_min: 3.91611e-06
