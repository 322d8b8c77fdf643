format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23282955916226855
  theta_minus: 0.28913611234862585
bezier:
  degree: 5
  coefficients:
    q31: [-0.27468050950399936, -0.14354161790936659, -0.17509719903062543, 0.43511091871756802, -0.063981329558643538, -0.0021046709612786221]
    q32: [-0.0021046709612786221, 0.037117907090418824, -0.31361354550949361, -0.62842878386316436, -0.5095160437779962, -0.27468050950399936]
    q41: [0.15618286192673897, 0.075653753417413275, 6.8319983459637357e-17, 4.7388952300036341e-17, 0.54123740323030634, 0.6549625278630864]
    q42: [0.6549625278630864, 0.72363666716996466, 0.89790174593539285, 1.3826616619861618, 0.40790863492515461, 0.15618286192673897]
properties:
  dtheta_plus: 0.85628315473679739
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 1.1822618687278748
  speed: 0.33833451841799134
  max_abs_torque: 47.563886048798722
  min_normal_force_mg: 0.78835891610538844
  max_friction_ratio: 0.45651327578463891
  swing_clearance_mid: 0.08046514418418943
  cost_of_transport: 0.19408592262142169
  torque_cost: 941.55646888529191
  zero_dynamics_eigenvalue: 0.57679811212331844
  impact_friction_ratio: 0.1535519562693754
  liftoff_velocity: 0.40136288927525976
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 941.554
  max_constraint_violation: 2.96059e-06
  feasible: true
  evaluations: 868
  seconds: 0.194486
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.99964e-06
  constraint.eigenvalue: -0.323202
  constraint.phase_velocity: -0.294508
  constraint.torque_q31: -0.899452
  constraint.torque_q32: -0.987799
  constraint.torque_q41: -0.94124
  constraint.torque_q42: -0.992371
  constraint.normal_force: -0.588359
  constraint.friction+: -0.0406492
  constraint.friction-: -0.288143
  constraint.torso: -0.824952
  constraint.contact_pull: 2.96059e-06
  constraint.reach: -0.4
  constraint.clearance: -2.44235e-10
  constraint.corner_previous_front: 1.10602e-08
  constraint.corner_current_front: -1.19968
  constraint.clearance_mid: -0.609303
  constraint.swing_descent: -4.90345
  constraint.touchdown_forward: 5.40993e-09
  constraint.impact_friction+: -0.645981
  constraint.impact_friction-: -0.342435
  constraint.liftoff: -0.311172
  constraint.speed_min: -0.127803
