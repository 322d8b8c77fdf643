format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22010927618193438
  theta_minus: 0.42100860933095374
bezier:
  degree: 5
  coefficients:
    q31: [-0.25943014112741991, -0.0095054390162125912, 0.06467499084956134, 0.10509973038725644, 0.26991171434118272, 0.38806434716190652]
    q32: [0.38806434716190652, 0.36487368737039017, -0.15368825947790596, -0.82802505585133079, -0.64845659033137248, -0.25943014112741991]
    q41: [0.16867874643605185, -0.028918077140113491, 0, 0, 2.8389500367309952e-17, 0.15592554088317517]
    q42: [0.15592554088317517, 0.44877560711089226, 1.8, 1.7999999999999998, 1.1696100995259429, 0.16867874643605185]
properties:
  dtheta_plus: 1.1941255218147768
  step_length: 0.5
  step_height: -0.050000000000000003
  step_duration: 0.68605977516302474
  speed: 0.72879946923165351
  max_abs_torque: 19.302899846439345
  min_normal_force_mg: 0.57297207676285955
  max_friction_ratio: 0.500013742204102
  swing_clearance_mid: 0.21762592368451003
  cost_of_transport: 0.13685332511561482
  torque_cost: 76.376622392155824
  zero_dynamics_eigenvalue: 0.51095485084080605
  impact_friction_ratio: 0.35311558228932838
  liftoff_velocity: 0.65045099831456343
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 76.3767
  max_constraint_violation: 7.82813e-06
  feasible: true
  evaluations: 698
  seconds: 0.11262
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: 5.86693e-07
  constraint.eigenvalue: -0.389045
  constraint.phase_velocity: -10.2404
  constraint.torque_q31: -0.997919
  constraint.torque_q32: -0.997297
  constraint.torque_q41: -0.999147
  constraint.torque_q42: -0.98344
  constraint.normal_force: -0.372972
  constraint.friction+: 7.82813e-06
  constraint.friction-: -0.318281
  constraint.torso: -0.916192
  constraint.reach: -0.4
  constraint.clearance: 9.78459e-07
  constraint.corner_previous_front: -0.61329
  constraint.corner_current_front: -3.15302
  constraint.clearance_mid: -3.35252
  constraint.swing_descent: -2.73795
  constraint.impact_friction+: -0.804436
  constraint.impact_friction-: -0.138503
  constraint.liftoff: -0.344407
  constraint.speed_min: -1.42933
