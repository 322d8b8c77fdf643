format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19286152729147127
  theta_minus: 0.52639631552645194
bezier:
  degree: 5
  coefficients:
    q31: [-0.20889701892005905, 0.025457374845615249, 0.12336191731846365, 0.1446698121173951, 0.33627528394255896, 0.42366539214858212]
    q32: [0.42366539214858212, 0.30540296425524022, -0.16751861574473048, -0.83918895602835331, -0.57675158691126793, -0.20889701892005905]
    q41: [0.13921598064306961, -0.040952224854180125, 6.9125194155120976e-17, 7.8419686685342414e-17, 0.084686873428647988, 0.31260684414163376]
    q42: [0.31260684414163376, 0.75966882393448798, 1.8, 1.8, 1.1620881576587074, 0.13921598064306961]
properties:
  dtheta_plus: 1.1945667353546574
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.63344938627719183
  speed: 0.86826195101770121
  max_abs_torque: 22.941886117849094
  min_normal_force_mg: 0.20000009015008177
  max_friction_ratio: 0.50004657413492171
  swing_clearance_mid: 0.22988244692643614
  cost_of_transport: 0.15082862639588235
  torque_cost: 85.483154484678607
  zero_dynamics_eigenvalue: 0.38390548673016905
  impact_friction_ratio: 0.3028343284176111
  liftoff_velocity: 0.76914358437052066
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 85.4832
  max_constraint_violation: 9.33133e-06
  feasible: true
  evaluations: 578
  seconds: 0.0930836
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 6.09829e-07
  constraint.eigenvalue: -0.516095
  constraint.phase_velocity: -16.0561
  constraint.torque_q31: -0.99703
  constraint.torque_q32: -0.996635
  constraint.torque_q41: -0.999279
  constraint.torque_q42: -0.976608
  constraint.normal_force: -3.49669e-07
  constraint.friction+: 9.33133e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.910713
  constraint.reach: -0.4
  constraint.clearance: 8.18262e-07
  constraint.corner_previous_front: -0.273492
  constraint.corner_current_front: -3.43495
  constraint.clearance_mid: -3.59765
  constraint.swing_descent: -3.62676
  constraint.impact_friction+: -0.768374
  constraint.impact_friction-: -0.188703
  constraint.liftoff: -0.336976
  constraint.speed_min: -1.8942
