format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12238269674011169
  theta_minus: 0.70405128615871015
bezier:
  degree: 5
  coefficients:
    q31: [0.0079933355060227418, 0.22917627175959004, 0.3382934547399965, 0.59825621852280741, 0.5870065838375722, 0.66538411762650507]
    q32: [0.66538411762650507, 0.61152226234187979, 0.049620264840184669, -0.26842037775765809, -0.26104803101321011, 0.0079933355060227418]
    q41: [0.14836287069726745, 0.017577948211871974, 1.9741929250553986e-17, 2.8102266200940099e-16, 0.31209983368045563, 0.48644927225394641]
    q42: [0.48644927225394641, 0.78905381553094989, 1.8, 1.8, 1.2196190138437997, 0.14836287069726745]
properties:
  dtheta_plus: 1.3443380755775767
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 0.55109527452599549
  speed: 1.0887409631956437
  max_abs_torque: 33.31677762721035
  min_normal_force_mg: 0.1973761787593854
  max_friction_ratio: 0.45791374280853792
  swing_clearance_mid: 0.25761152464382514
  cost_of_transport: 0.18280518174718366
  torque_cost: 132.63209192300442
  zero_dynamics_eigenvalue: 0.30458672200698783
  impact_friction_ratio: 0.27542663478575607
  liftoff_velocity: 0.78009329710251063
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.632
  max_constraint_violation: 7.22888e-06
  feasible: true
  evaluations: 580
  seconds: 0.095697
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -7.22888e-06
  constraint.eigenvalue: -0.595413
  constraint.phase_velocity: -30.1521
  constraint.torque_q31: -0.996355
  constraint.torque_q32: -0.996355
  constraint.torque_q41: -0.993309
  constraint.torque_q42: -0.950666
  constraint.normal_force: 4.06595e-06
  constraint.friction+: -0.0118687
  constraint.friction-: -0.136543
  constraint.torso: -0.657598
  constraint.reach: -0.4
  constraint.clearance: -3.18123e-07
  constraint.corner_previous_front: -0.0587363
  constraint.corner_current_front: -3.66519
  constraint.clearance_mid: -4.15223
  constraint.swing_descent: -5.13521
  constraint.impact_friction+: -0.747589
  constraint.impact_friction-: -0.216511
  constraint.liftoff: -0.274516
  constraint.speed_min: -2.62916
