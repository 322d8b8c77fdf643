format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56064832545971321
  theta_minus: 0.31682171040477736
bezier:
  degree: 5
  coefficients:
    q31: [-1.6078760658873446, -2.1608557682961829, -0.20106590107721717, -0.12809412599402112, -0.5978216249251157, -0.18160090912955534]
    q32: [-0.18160090912955534, 0.19876729800473242, 1.4999999999549198, -1.4999999999337117, -1.4999999997874001, -1.6078760658873446]
    q41: [1.2, 1.528216539981774, 0, 0, 1.6026527214180744, 0.10238975821340227]
    q42: [0.10238975821340227, -1.4571609263049534, 1.8, 1.8, 1.7071743029416162, 1.2]
properties:
  dtheta_plus: 0.4528077869575442
  step_length: 0.59999999999999987
  step_height: 0.20000000000000001
  step_duration: 798498.06169212132
  speed: 7.5141071567352558e-07
  max_abs_torque: 71.154090710278211
  min_normal_force_mg: 0.67424829248163409
  max_friction_ratio: 0.35609108758481473
  swing_clearance_mid: 0.20304125899675701
  cost_of_transport: 0.74775371820874947
  torque_cost: 3161348735.6632619
  zero_dynamics_eigenvalue: 0.47204303938481368
  impact_friction_ratio: 0.24108390781316855
  liftoff_velocity: 0.024663454723189954
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.95918e+09
  max_constraint_violation: 21.6081
  feasible: false
  evaluations: 1390
  seconds: 0.244074
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -0.413095
  constraint.eigenvalue: -0.427957
  constraint.phase_velocity: 21.6081
  constraint.torque_q31: -0.649952
  constraint.torque_q32: -0.709086
  constraint.torque_q41: -0.000154254
  constraint.torque_q42: -0.916788
  constraint.normal_force: 0.0400716
  constraint.friction+: -0.288947
  constraint.friction-: 0.129019
  constraint.torso: 0.000621525
  constraint.reach: -0.4
  constraint.clearance: 0.0923111
  constraint.corner_current_back: -3.34356
  constraint.corner_target_near: 1.4371e-08
  constraint.clearance_mid: -3.06083
  constraint.swing_descent: -8.314
  constraint.impact_friction+: -0.720443
  constraint.impact_friction-: -0.251705
  constraint.liftoff: -0.0519395
  constraint.speed_min: 0.999995
