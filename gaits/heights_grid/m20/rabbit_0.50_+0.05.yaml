format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36568450751914788
  theta_minus: 0.28564752565744672
bezier:
  degree: 5
  coefficients:
    q31: [-0.98650285267599147, -1.1985607339194053, -0.37850788904325805, 0.35779995204070508, -0.14745644212137551, -0.07886457891322729]
    q32: [-0.07886457891322729, -0.28647765341832454, 0.079929261339644023, -0.83401475576968453, -1.5, -0.98650285267599147]
    q41: [0.56679805270162931, 0.75783772022208973, 7.8496322776531665e-18, 2.0951969665171214e-16, 3.4562969873580691e-17, 0.054185571529290107]
    q42: [0.054185571529290107, 0.21743635807048761, 1.8, 1.8, 1.7608657661926388, 0.56679805270162931]
properties:
  dtheta_plus: 0.72811818994638622
  step_length: 0.49999999999999983
  step_height: 0.050000000000000003
  step_duration: 1.3403174779534348
  speed: 0.3730459448782707
  max_abs_torque: 69.659186203960715
  min_normal_force_mg: 1.0930214954399131
  max_friction_ratio: 0.39244750250502936
  swing_clearance_mid: 0.22991431899443637
  cost_of_transport: 0.36438194314553879
  torque_cost: 2893.1315545622579
  zero_dynamics_eigenvalue: 0.54693635101711846
  impact_friction_ratio: 0.29024101936406177
  liftoff_velocity: 0.25010835461522868
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2893.12
  max_constraint_violation: 2.97719e-06
  feasible: true
  evaluations: 750
  seconds: 0.119139
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.97719e-06
  constraint.eigenvalue: -0.353064
  constraint.phase_velocity: -0.666102
  constraint.torque_q31: -0.786336
  constraint.torque_q32: -0.941208
  constraint.torque_q41: -0.885606
  constraint.torque_q42: -0.982078
  constraint.normal_force: -0.89302
  constraint.friction+: -0.117557
  constraint.friction-: -0.437292
  constraint.torso: -0.315102
  constraint.reach: -0.4
  constraint.clearance: -8.18215e-08
  constraint.corner_current_back: -4.24401
  constraint.corner_target_near: -4.78495e-08
  constraint.clearance_mid: -3.59829
  constraint.swing_descent: -9.83897
  constraint.impact_friction+: -0.758922
  constraint.impact_friction-: -0.201446
  constraint.liftoff: -0.211614
  constraint.speed_min: -0.243523
