format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1756864775089535
  theta_minus: 0.6264879296747885
bezier:
  degree: 5
  coefficients:
    q31: [-0.17150456803721828, 0.062222315609977236, 0.1046806044222775, 0.22277672358821254, 0.3763611772056959, 0.5005584768008684]
    q32: [0.5005584768008684, 0.38389673837493726, -0.22290216929836895, -0.77757582347742915, -0.56625980233722928, -0.17150456803721828]
    q41: [0.12343743045418736, -0.050391432747863438, 0, 8.8404054463877977e-17, 0.19135120760926774, 0.38366015514549806]
    q42: [0.38366015514549806, 0.80780575969521207, 1.8, 1.7999999999999998, 1.2619632714137015, 0.12343743045418736]
properties:
  dtheta_plus: 1.2192806378688827
  step_length: 0.59999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.62208888296209097
  speed: 0.96449240041565387
  max_abs_torque: 35.329678152764551
  min_normal_force_mg: 0.19374906913289372
  max_friction_ratio: 0.43802684908014944
  swing_clearance_mid: 0.23794116850584449
  cost_of_transport: 0.18971638646446842
  torque_cost: 117.12057664421977
  zero_dynamics_eigenvalue: 0.32128115557460107
  impact_friction_ratio: 0.26697686050800318
  liftoff_velocity: 0.78293525421939347
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 117.12
  max_constraint_violation: 8.14122e-06
  feasible: true
  evaluations: 529
  seconds: 0.107594
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -6.96134e-06
  constraint.eigenvalue: -0.578719
  constraint.phase_velocity: -19.9969
  constraint.torque_q31: -0.99613
  constraint.torque_q32: -0.993331
  constraint.torque_q41: -0.997913
  constraint.torque_q42: -0.944525
  constraint.normal_force: 8.14122e-06
  constraint.friction+: -0.0159873
  constraint.friction-: -0.155697
  constraint.torso: -0.890166
  constraint.reach: -0.4
  constraint.clearance: -3.49722e-07
  constraint.corner_previous_front: -0.125001
  constraint.corner_current_front: -3.69618
  constraint.clearance_mid: -3.75882
  constraint.swing_descent: -4.02957
  constraint.impact_friction+: -0.741023
  constraint.impact_friction-: -0.225138
  constraint.liftoff: -0.294381
  constraint.speed_min: -2.21499
