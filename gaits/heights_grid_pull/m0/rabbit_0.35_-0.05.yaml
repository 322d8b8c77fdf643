format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21663921833090488
  theta_minus: 0.23913971415123603
bezier:
  degree: 5
  coefficients:
    q31: [-0.25400875990312238, -0.24286873856223734, -0.16078859991213046, 0.35397699429803664, -0.10551990723987169, -0.10840247979240612]
    q32: [-0.10840247979240612, -0.14519463385461165, -0.62569134536236604, -0.46438068462109844, -0.35319233758931451, -0.25400875990312238]
    q41: [0.07482510443706733, 0.14035623910758011, 0, 0, 0.52756471083836609, 0.69517040917991668]
    q42: [0.69517040917991668, 0.83448038602586028, 1.6075838707575887, 0.59573497373960682, 9.8892155383123632e-17, 0.07482510443706733]
properties:
  dtheta_plus: 0.68436817512691317
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 1.1666578750989771
  speed: 0.30000226070587027
  max_abs_torque: 40.711481954329919
  min_normal_force_mg: 0.80020782203544716
  max_friction_ratio: 0.40218625948407583
  swing_clearance_mid: 0.069458856054953888
  cost_of_transport: 0.20523591477721198
  torque_cost: 1088.2360008273986
  zero_dynamics_eigenvalue: 0.60314946485971577
  impact_friction_ratio: 0.087916516021165958
  liftoff_velocity: 0.35601864194294092
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1088.24
  max_constraint_violation: 2.20752e-06
  feasible: true
  evaluations: 987
  seconds: 0.249463
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: 3.36943e-07
  constraint.eigenvalue: -0.296851
  constraint.phase_velocity: -0.138194
  constraint.torque_q31: -0.926337
  constraint.torque_q32: -0.991608
  constraint.torque_q41: -0.946518
  constraint.torque_q42: -0.993743
  constraint.normal_force: -0.602248
  constraint.friction+: -0.0892248
  constraint.friction-: -0.356484
  constraint.torso: -0.86941
  constraint.contact_pull: -4.68922e-09
  constraint.reach: -0.0506672
  constraint.clearance: 2.20752e-06
  constraint.corner_previous_front: -0.178479
  constraint.corner_current_front: -1.07747
  constraint.clearance_mid: -0.389177
  constraint.swing_descent: -5.86353
  constraint.touchdown_forward: -5.88846
  constraint.impact_friction+: -0.585658
  constraint.impact_friction-: -0.4105
  constraint.liftoff: -0.340292
  constraint.speed_min: -4.16368e-06
