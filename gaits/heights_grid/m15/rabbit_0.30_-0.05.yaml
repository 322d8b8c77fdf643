format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12018058683855298
  theta_minus: 0.26851217633675128
bezier:
  degree: 5
  coefficients:
    q31: [-0.1453750472565114, 0.050415072980170089, 0.05806112950573545, 0.030798935530653996, 0.084030618186891087, 0.035341632974360729]
    q32: [0.035341632974360729, -0.11047939256052745, -0.5103798042625084, -0.83687006639953809, -0.42107544832248783, -0.1453750472565114]
    q41: [0.13282304903499575, -0.075562585267291871, 1.4706289183963526e-17, 1.9240290379835019e-17, 0.22742036947363442, 0.54877521492386006]
    q42: [0.54877521492386006, 0.99313534115121427, 1.8, 1.7120508925295452, 0.8537822745755711, 0.13282304903499575]
properties:
  dtheta_plus: 0.75347231282979077
  step_length: 0.29999999999999999
  step_height: -0.050000000000000003
  step_duration: 0.56788245108206181
  speed: 0.52827834251326167
  max_abs_torque: 14.822662297808314
  min_normal_force_mg: 0.18579264023836251
  max_friction_ratio: 0.31101343835699979
  swing_clearance_mid: 0.2000989628910298
  cost_of_transport: 0.15931886537468717
  torque_cost: 71.228081045556493
  zero_dynamics_eigenvalue: 0.47326888380289484
  impact_friction_ratio: 0.18921108283591875
  liftoff_velocity: 0.69916479227676387
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 71.2281
  max_constraint_violation: 6.88487e-06
  feasible: true
  evaluations: 3536
  seconds: 0.563133
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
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
  constraint.periodicity: 3.33623e-07
  constraint.eigenvalue: -0.426731
  constraint.phase_velocity: -5.34057
  constraint.torque_q31: -0.999046
  constraint.torque_q32: -0.990235
  constraint.torque_q41: -0.998559
  constraint.torque_q42: -0.99631
  constraint.normal_force: 6.88487e-06
  constraint.friction+: -0.0403364
  constraint.friction-: -0.14742
  constraint.torso: -0.927121
  constraint.reach: -0.4
  constraint.clearance: 2.37869e-07
  constraint.corner_previous_front: -0.548283
  constraint.corner_current_front: -2.64539
  constraint.clearance_mid: -3.00198
  constraint.swing_descent: -6.3415
  constraint.impact_friction+: -0.677196
  constraint.impact_friction-: -0.305371
  constraint.liftoff: -0.523133
  constraint.speed_min: -0.760927
