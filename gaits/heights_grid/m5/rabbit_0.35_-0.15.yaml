format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095333832945653035
  theta_minus: 0.40207616251518252
bezier:
  degree: 5
  coefficients:
    q31: [-0.052189250563049308, 0.16489591923952618, -0.00078522850975001521, 0.18314077824451608, 0.061082928425985505, 0.010501184290105312]
    q32: [0.010501184290105312, -0.092808097294419412, -0.74168690686375793, -0.51380548737570308, -0.2963308105564324, -0.052189250563049308]
    q41: [0.13991099509865587, -0.11817981879510733, 1.0200897193122344e-17, 0.28201764159608672, 0.70801279876756118, 1.0093501163140177]
    q42: [1.0093501163140177, 1.350339114478206, 1.8, 1.8, 0.94867493289486482, 0.13991099509865587]
properties:
  dtheta_plus: 0.69283517046980481
  step_length: 0.34999999999999998
  step_height: -0.14999999999999999
  step_duration: 0.62924239834360951
  speed: 0.55622443897824569
  max_abs_torque: 14.377005237996439
  min_normal_force_mg: 0.19939481339932683
  max_friction_ratio: 0.2260656929468384
  swing_clearance_mid: 0.22563534375310654
  cost_of_transport: 0.28260800946324588
  torque_cost: 189.31023055500765
  zero_dynamics_eigenvalue: 0.2704699224819358
  impact_friction_ratio: 0.1627908053599473
  liftoff_velocity: 0.6753964335245688
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 189.31
  max_constraint_violation: 1.85353e-06
  feasible: true
  evaluations: 799
  seconds: 0.129619
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 3.75122e-07
  constraint.eigenvalue: -0.62953
  constraint.phase_velocity: -5.12689
  constraint.torque_q31: -0.997397
  constraint.torque_q32: -0.991338
  constraint.torque_q41: -0.994084
  constraint.torque_q42: -0.990826
  constraint.normal_force: 1.85353e-06
  constraint.friction+: -0.084689
  constraint.friction-: -0.106919
  constraint.torso: -0.8115
  constraint.reach: -0.4
  constraint.clearance: -1.17952e-09
  constraint.corner_previous_front: -0.147102
  constraint.corner_current_front: -3.29153
  constraint.clearance_mid: -3.51271
  constraint.swing_descent: -8.1661
  constraint.impact_friction+: -0.654179
  constraint.impact_friction-: -0.332828
  constraint.liftoff: -0.357868
  constraint.speed_min: -0.854081
