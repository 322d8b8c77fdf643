format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25848005163949583
  theta_minus: 0.37847734807010158
bezier:
  degree: 5
  coefficients:
    q31: [-0.27814718395612531, -0.39779383280383412, -0.20338967323973631, 0.90987783410785195, -0.072408346867759418, -0.12937947535569455]
    q32: [-0.12937947535569455, -0.34957032747126127, -0.81327739371778718, 0.17784103523408099, -0.47708689158392292, -0.27814718395612531]
    q41: [0.19341185975724712, 0.0036122434522905533, 8.1526921173226408e-21, 0.32029967428621242, 1.0244746333452441, 1.1697912419755803]
    q42: [1.1697912419755803, 1.1622324048421016, 1.6695457297130367, 0.60875293936071462, 0.62919356742493537, 0.19341185975724712]
properties:
  dtheta_plus: 0.60958016818997285
  step_length: 0.4499999999999999
  step_height: -0.14999999999999999
  step_duration: 1.3654715380273978
  speed: 0.32955648467787452
  max_abs_torque: 62.919133821787966
  min_normal_force_mg: 0.79665703238765184
  max_friction_ratio: 0.50000000301514114
  swing_clearance_mid: 0.094894416065953446
  cost_of_transport: 0.42898916621135003
  torque_cost: 3083.2712376551667
  zero_dynamics_eigenvalue: 0.49838369525378678
  impact_friction_ratio: 0.16192758117554659
  liftoff_velocity: 0.28968604998005265
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3083.26
  max_constraint_violation: 5.00632e-06
  feasible: true
  evaluations: 1802
  seconds: 0.320282
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: -3.24907e-06
  constraint.eigenvalue: -0.401616
  constraint.phase_velocity: -0.445518
  constraint.torque_q31: -0.945432
  constraint.torque_q32: -0.974927
  constraint.torque_q41: -0.824696
  constraint.torque_q42: -0.997667
  constraint.normal_force: -0.596697
  constraint.friction+: 5.60022e-07
  constraint.friction-: -0.397404
  constraint.torso: -0.431623
  constraint.contact_pull: 5.00632e-06
  constraint.reach: -0.394749
  constraint.clearance: -5.07874e-09
  constraint.corner_previous_front: -3.63866e-08
  constraint.corner_current_front: -1.76942
  constraint.clearance_mid: -0.897888
  constraint.swing_descent: -6.56479
  constraint.touchdown_forward: 7.38462e-08
  constraint.impact_friction+: -0.653417
  constraint.impact_friction-: -0.333725
  constraint.liftoff: -0.197412
  constraint.speed_min: -0.0985827
