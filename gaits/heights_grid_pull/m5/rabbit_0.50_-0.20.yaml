format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22786074835888226
  theta_minus: 0.50536354256172211
bezier:
  degree: 5
  coefficients:
    q31: [-0.032779102880319488, -0.71302143603130808, 0.75314519896236165, 0.28771505811085601, 0.39458358333728472, 0.16428503445824338]
    q32: [0.16428503445824338, -0.80451275278696488, -0.38609001271311638, -0.58909299613922128, -0.090603888442897268, -0.032779102880319488]
    q41: [0.12767969283591674, -0.21613772047060076, 0.089864369818743656, 0.74397395160815638, 0.94987264467126797, 1.2]
    q42: [1.2, 1.4140118706321914, 1.7692601540753068, 1.0905054394902127, 0.59265961669835887, 0.12767969283591674]
properties:
  dtheta_plus: 0.37918857768637843
  step_length: 0.49999999999999994
  step_height: -0.20000000000000001
  step_duration: 1.5373191181487929
  speed: 0.32524151563410553
  max_abs_torque: 84.129947747571038
  min_normal_force_mg: 0.88751184503863589
  max_friction_ratio: 0.18874480269015786
  swing_clearance_mid: 0.13495818380975694
  cost_of_transport: 0.50672136762185271
  torque_cost: 4660.8790364518891
  zero_dynamics_eigenvalue: 0.44216792395662935
  impact_friction_ratio: 0.16302257107852675
  liftoff_velocity: 0.31308826661398337
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4660.86
  max_constraint_violation: 7.03477e-06
  feasible: true
  evaluations: 2958
  seconds: 0.724301
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: -5.86081e-06
  constraint.eigenvalue: -0.457832
  constraint.phase_velocity: -0.0601942
  constraint.torque_q31: -0.864289
  constraint.torque_q32: -0.991961
  constraint.torque_q41: -0.68543
  constraint.torque_q42: -0.998007
  constraint.normal_force: -0.687512
  constraint.friction+: -0.276243
  constraint.friction-: -0.403631
  constraint.torso: -0.263301
  constraint.contact_pull: 7.03477e-06
  constraint.reach: -0.373629
  constraint.clearance: 1.23892e-10
  constraint.corner_previous_front: -1.74521e-08
  constraint.corner_current_front: -3.18512
  constraint.clearance_mid: -1.69916
  constraint.swing_descent: -7.30517
  constraint.touchdown_forward: -1.51205e-09
  constraint.impact_friction+: -0.654384
  constraint.impact_friction-: -0.332587
  constraint.liftoff: -0.209701
  constraint.speed_min: -0.0842778
