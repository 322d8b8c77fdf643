format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42315470176741288
  theta_minus: 0.29154497712639343
bezier:
  degree: 5
  coefficients:
    q31: [-1.286525399177008, -2.1122332880295902, -0.82393680735186126, 0.055950796349248939, 0.36383791046353325, -0.14365234090314222]
    q32: [-0.14365234090314222, -0.95155840698855787, 1.499999999063738, -1.3597756382305823, -1.499999999576815, -1.286525399177008]
    q41: [1.1792247535248552, 1.6168175550223578, 2.0308846355938256e-10, 1.3024745043197909, 2.685757771890221e-10, 0.32287799476473616]
    q42: [0.32287799476473616, 0.78239362530295253, 1.7999999999683201, 1.7454270402099932, 1.795653499862857, 1.1792247535248552]
properties:
  dtheta_plus: 0.4384627260117131
  step_length: 0.5
  step_height: 0.14999999999999999
  step_duration: 463364.43974407687
  speed: 1.0790642464410033e-06
  max_abs_torque: 130.90806671042083
  min_normal_force_mg: 0.94595309373351288
  max_friction_ratio: 0.35780367757743148
  swing_clearance_mid: 0.25877218805847502
  cost_of_transport: 0.98655808331644723
  torque_cost: 4733984487.341053
  zero_dynamics_eigenvalue: 0.41567278686971759
  impact_friction_ratio: 0.18200796006272904
  liftoff_velocity: 0.05384311449431195
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 23515.3
  max_constraint_violation: 0.172718
  feasible: false
  evaluations: 2547
  seconds: 0.451391
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.172718
  constraint.eigenvalue: -0.484327
  constraint.phase_velocity: -1.32489
  constraint.torque_q31: 0.0188331
  constraint.torque_q32: -0.739541
  constraint.torque_q41: -0.0288663
  constraint.torque_q42: -0.974333
  constraint.normal_force: -0.666112
  constraint.friction+: -0.227142
  constraint.friction-: -0.139368
  constraint.torso: 0.0206603
  constraint.contact_pull: -0.177983
  constraint.reach: -0.0983279
  constraint.clearance: 0.0341413
  constraint.corner_current_back: -4.00772
  constraint.corner_target_near: -2.40419
  constraint.clearance_mid: -4.17544
  constraint.swing_descent: -18.9373
  constraint.touchdown_forward: -5.63807
  constraint.impact_friction+: -0.312852
  constraint.impact_friction-: -0.670985
  constraint.liftoff: -0.0867587
  constraint.speed_min: -0.188509
