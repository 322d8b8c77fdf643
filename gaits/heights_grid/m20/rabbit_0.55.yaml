format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33844756303380702
  theta_minus: 0.36719574111717113
bezier:
  degree: 5
  coefficients:
    q31: [-0.71481856059855831, -0.74780440827721628, -0.14437938893925892, 0.15254479970809323, -0.074379462597712748, 0.12761818839033781]
    q32: [0.12761818839033781, -0.002308689510244738, 0.25687030183619519, -0.36678400059414712, -1.2352796789994249, -0.71481856059855831]
    q41: [0.29102858818689964, 0.32025217258580929, 3.212372452461934e-19, 2.1327866095389655e-17, 3.0400012476956839e-18, 0.017441698511063579]
    q42: [0.017441698511063579, 0.19333390934870376, 0.99462047831644407, 1.0344434363716917, 1.5114386576784458, 0.29102858818689964]
properties:
  dtheta_plus: 0.85044841036057917
  step_length: 0.54999999999999993
  step_duration: 1.2291614352017592
  speed: 0.44745953155430784
  max_abs_torque: 54.493762495742118
  min_normal_force_mg: 0.60730309037118224
  max_friction_ratio: 0.4999962941634295
  swing_clearance_mid: 0.12157314320280643
  cost_of_transport: 0.22015564830476742
  torque_cost: 972.31171165578712
  zero_dynamics_eigenvalue: 0.52840162609834052
  impact_friction_ratio: 0.40567853752495769
  liftoff_velocity: 0.42070879060153543
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 972.297
  max_constraint_violation: 9.86996e-06
  feasible: true
  evaluations: 1786
  seconds: 0.277142
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -9.86996e-06
  constraint.eigenvalue: -0.371598
  constraint.phase_velocity: -1.47891
  constraint.torque_q31: -0.907928
  constraint.torque_q32: -0.868015
  constraint.torque_q41: -0.993562
  constraint.torque_q42: -0.948061
  constraint.normal_force: -0.407295
  constraint.friction+: -5.23529e-07
  constraint.friction-: -0.461369
  constraint.torso: -0.54947
  constraint.reach: -0.4
  constraint.clearance: -0.121347
  constraint.clearance_mid: -1.43146
  constraint.swing_descent: -3.63985
  constraint.impact_friction+: -0.839248
  constraint.impact_friction-: -0.0874031
  constraint.liftoff: -0.25545
  constraint.speed_min: -0.491626
