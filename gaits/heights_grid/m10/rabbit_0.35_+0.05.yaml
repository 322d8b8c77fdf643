format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.276484995439713
  theta_minus: 0.17906776504445709
bezier:
  degree: 5
  coefficients:
    q31: [-0.86809003661138751, -0.83730649863589413, -0.41069473907601034, 0.23834864931782396, -0.19763015811375145, -0.20113007287113988]
    q32: [-0.20113007287113988, -0.40265774880858063, -0.5206476951756146, -1.2886918548132142, -1.499997000001499, -0.86809003661138751]
    q41: [0.61423813080561485, 0.49732658717098766, 0, 0, 0, 0.19142372429345975]
    q42: [0.19142372429345975, 0.49941433047474393, 1.7999999999999998, 1.7999999999999972, 1.7999999999999994, 0.61423813080561485]
properties:
  dtheta_plus: 0.62276068440827759
  step_length: 0.34999999999999992
  step_height: 0.050000000000000003
  step_duration: 1.0966251396343054
  speed: 0.31916102171131638
  max_abs_torque: 46.666154464783169
  min_normal_force_mg: 0.64528838056245086
  max_friction_ratio: 0.4571945798478329
  swing_clearance_mid: 0.21524514908310249
  cost_of_transport: 0.42313826229180279
  torque_cost: 1861.1621766620028
  zero_dynamics_eigenvalue: 0.5592986266273241
  impact_friction_ratio: 0.094173531974351452
  liftoff_velocity: 0.37086212663999468
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1861.16
  max_constraint_violation: 8.98265e-07
  feasible: true
  evaluations: 1192
  seconds: 0.19209
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 8.98265e-07
  constraint.eigenvalue: -0.340701
  constraint.phase_velocity: -0.964509
  constraint.torque_q31: -0.903704
  constraint.torque_q32: -0.935493
  constraint.torque_q41: -0.912771
  constraint.torque_q42: -0.953443
  constraint.normal_force: -0.445289
  constraint.friction+: -0.0276222
  constraint.friction-: -0.440364
  constraint.torso: -0.461128
  constraint.reach: -0.4
  constraint.clearance: 7.49902e-07
  constraint.corner_current_back: -4.01538
  constraint.corner_target_near: -0.826085
  constraint.clearance_mid: -3.3049
  constraint.swing_descent: -17.2153
  constraint.impact_friction+: -0.591556
  constraint.impact_friction-: -0.404039
  constraint.liftoff: -0.392789
  constraint.speed_min: -0.0638645
