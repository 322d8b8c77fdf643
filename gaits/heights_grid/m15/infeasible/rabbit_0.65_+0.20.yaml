format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.64947371866319681
  theta_minus: 0.27528197877944816
bezier:
  degree: 5
  coefficients:
    q31: [-1.4497682122264246, -2.1566904102677422, -1.0500330999147973, 0.32775807189576206, -0.41580471178387568, -0.083406694895642786]
    q32: [-0.083406694895642786, 0.26585255752594478, 0.23518532769720607, -0.31847798483600986, -1.5, -1.4497682122264246]
    q41: [0.92854312854082177, 1.6563491587206474, 0, 0, 0.93733682388697859, 0.045331488764547907]
    q42: [0.045331488764547907, -1.2444962660740164, 1.7998998040351277, 1.7903955767628732, 1.048895120505857, 0.92854312854082177]
properties:
  dtheta_plus: 0
  step_length: 0.65000000000000002
  step_height: 0.20000000000000001
  step_duration: 924755.69744264288
  speed: 7.028883431565078e-07
  max_abs_torque: 78.030019707584415
  min_normal_force_mg: 0.99359246987548244
  max_friction_ratio: 0.42692696927915241
  swing_clearance_mid: 0.19524298176728527
  cost_of_transport: 0.5968690900737107
  torque_cost: 3759638929.3540907
  zero_dynamics_eigenvalue: 0.40503651465970425
  impact_friction_ratio: 0.15427351815363749
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.06307e+08
  max_constraint_violation: 1.48899
  feasible: false
  evaluations: 3437
  seconds: 0.619793
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.739202
  constraint.eigenvalue: -0.494963
  constraint.phase_velocity: 1.48899
  constraint.torque_q31: 0.0187682
  constraint.torque_q32: -0.826401
  constraint.torque_q41: -0.137289
  constraint.torque_q42: -0.926384
  constraint.normal_force: -0.488153
  constraint.friction+: -0.262548
  constraint.friction-: 0.270678
  constraint.torso: 0.00085287
  constraint.reach: -0.4
  constraint.clearance: 0.193134
  constraint.corner_current_back: -2.58598
  constraint.corner_target_near: -0.132736
  constraint.clearance_mid: -2.90486
  constraint.swing_descent: -8.43207
  constraint.impact_friction+: -0.646624
  constraint.impact_friction-: -0.341684
  constraint.liftoff: -0.05612
  constraint.speed_min: 0.999971
