format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27277677742950429
  theta_minus: 0.37619310655533988
bezier:
  degree: 5
  coefficients:
    q31: [-0.2368316309905133, -0.21039913554028516, -0.14338867534497829, 0.37276536541557548, 0.075274340348779112, 0.17781426982376608]
    q32: [0.17781426982376608, 0.22772934873536194, -0.17238026696886952, -0.75168086746924923, -0.33303689387749935, -0.2368316309905133]
    q41: [0.038314649193758106, 0.14562396796020308, 0, 0, 0.45974352950144698, 0.50696261553488775]
    q42: [0.50696261553488775, 0.51327817409654852, 0.83042622164113933, 1.4110427230153002, 0, 0.038314649193758106]
properties:
  dtheta_plus: 0.98730100272638954
  step_length: 0.49999999999999989
  step_height: -0.050000000000000003
  step_duration: 1.2037072076199098
  speed: 0.41538340622604553
  max_abs_torque: 35.363281557592792
  min_normal_force_mg: 0.79945425012226978
  max_friction_ratio: 0.46074253325131204
  swing_clearance_mid: 0.061039080064658524
  cost_of_transport: 0.12776474594791917
  torque_cost: 796.89339530214215
  zero_dynamics_eigenvalue: 0.58851395389952665
  impact_friction_ratio: 0.24017561712943741
  liftoff_velocity: 0.43364452247783158
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 796.891
  max_constraint_violation: 2.66158e-06
  feasible: true
  evaluations: 733
  seconds: 0.189328
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.69757e-06
  constraint.eigenvalue: -0.311486
  constraint.phase_velocity: -0.709155
  constraint.torque_q31: -0.951415
  constraint.torque_q32: -0.987249
  constraint.torque_q41: -0.944725
  constraint.torque_q42: -0.983556
  constraint.normal_force: -0.599466
  constraint.friction+: -0.0385482
  constraint.friction-: -0.26801
  constraint.torso: -0.844798
  constraint.contact_pull: 2.66158e-06
  constraint.reach: -0.4
  constraint.clearance: -1.60161e-09
  constraint.corner_previous_front: -0.00870151
  constraint.corner_current_front: -0.801086
  constraint.clearance_mid: -0.220782
  constraint.swing_descent: -4.13854
  constraint.touchdown_forward: -6.29161e-09
  constraint.impact_friction+: -0.719709
  constraint.impact_friction-: -0.25264
  constraint.liftoff: -0.295833
  constraint.speed_min: -0.384635
