format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1728569723245244
  theta_minus: 0.20671287982715283
bezier:
  degree: 5
  coefficients:
    q31: [-0.31795709501610075, -0.079207808438812449, -0.0045023545690531189, 0.038151464112197525, 0.074221844835019812, 0.12185177759493059]
    q32: [0.12185177759493059, 0.10348309048535692, -0.36437002491002157, -0.81843205426702192, -0.70219960509199952, -0.31795709501610075]
    q41: [0.27528860815721734, -0.003684621322033732, 0, 6.2609281905082174e-18, 3.8773592763382718e-20, 0.15481056723850914]
    q42: [0.15481056723850914, 0.3642419261718377, 1.7999999999999987, 1.8, 1.1936315139163995, 0.27528860815721734]
properties:
  dtheta_plus: 0.80522667208975607
  step_length: 0.29999999999999999
  step_duration: 0.75498458982297256
  speed: 0.39735910380679884
  max_abs_torque: 17.832506584460532
  min_normal_force_mg: 0.75432687270975363
  max_friction_ratio: 0.31093112823903712
  swing_clearance_mid: 0.19937242721063511
  cost_of_transport: 0.1744802734703372
  torque_cost: 119.52974649166782
  zero_dynamics_eigenvalue: 0.7049760223421998
  impact_friction_ratio: 0.29265618717095798
  liftoff_velocity: 0.44637733793444112
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 119.53
  max_constraint_violation: 3.85253e-07
  feasible: true
  evaluations: 531
  seconds: 0.131219
  nlopt_status: 3
  settings.step_length: 0.3
  settings.speed: free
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
  constraint.periodicity: 3.17861e-07
  constraint.eigenvalue: -0.195024
  constraint.phase_velocity: -2.11515
  constraint.torque_q31: -0.994312
  constraint.torque_q32: -0.997501
  constraint.torque_q41: -0.99813
  constraint.torque_q42: -0.985867
  constraint.normal_force: -0.554327
  constraint.friction+: -0.16871
  constraint.friction-: -0.327718
  constraint.torso: -0.953169
  constraint.clearance: 3.85253e-07
  constraint.clearance_mid: -2.98745
  constraint.swing_descent: -5.56764
  constraint.impact_friction+: -0.760747
  constraint.impact_friction-: -0.198997
  constraint.liftoff: -0.422275
  constraint.speed_min: -0.324529
