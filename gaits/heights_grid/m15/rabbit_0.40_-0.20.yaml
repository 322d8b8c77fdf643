format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.092767006466264512
  theta_minus: 0.50112398513954937
bezier:
  degree: 5
  coefficients:
    q31: [-0.023909219586238012, 0.17237557262934664, -0.04221439143743895, 0.33008056864213753, 0.12674610523288676, 0.07067477166498401]
    q32: [0.07067477166498401, -0.096421172698505336, -0.82667374489602263, -0.3064080151406694, -0.28013926652192472, -0.023909219586238012]
    q41: [0.11750350799254954, -0.1826132241845454, 0, 0.29262686166715046, 0.80565924409371248, 1.116117508701733]
    q42: [1.116117508701733, 1.5067043511813674, 1.8, 1.8, 1.1044062811808202, 0.11750350799254954]
properties:
  dtheta_plus: 0.61403047714751979
  step_length: 0.39999999999999997
  step_height: -0.20000000000000001
  step_duration: 0.70564215837209521
  speed: 0.56685955516432485
  max_abs_torque: 31.791440939469986
  min_normal_force_mg: 0.19995222984821417
  max_friction_ratio: 0.2494398252970349
  swing_clearance_mid: 0.24275164435505092
  cost_of_transport: 0.37757707847722771
  torque_cost: 333.17121572223471
  zero_dynamics_eigenvalue: 0.21747841464947479
  impact_friction_ratio: 0.15018718799785313
  liftoff_velocity: 0.62661282617085956
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 333.171
  max_constraint_violation: 6.30802e-06
  feasible: true
  evaluations: 765
  seconds: 0.135604
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.28691e-06
  constraint.eigenvalue: -0.682522
  constraint.phase_velocity: -4.55322
  constraint.torque_q31: -0.9924
  constraint.torque_q32: -0.990613
  constraint.torque_q41: -0.987678
  constraint.torque_q42: -0.95508
  constraint.normal_force: 6.30802e-06
  constraint.friction+: -0.105159
  constraint.friction-: -0.0533737
  constraint.torso: -0.76823
  constraint.reach: -0.4
  constraint.clearance: -1.16137e-06
  constraint.corner_previous_front: -0.109108
  constraint.corner_current_front: -3.71161
  constraint.clearance_mid: -3.85503
  constraint.swing_descent: -7.70366
  constraint.impact_friction+: -0.642976
  constraint.impact_friction-: -0.345933
  constraint.liftoff: -0.282493
  constraint.speed_min: -0.889535
