format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30008473585641149
  theta_minus: 0.33987880101599499
bezier:
  degree: 5
  coefficients:
    q31: [-0.74553514692740941, -0.70634992763153437, -0.39168310143629254, 0.10692718470536028, -0.082833672516664472, 0.039485589855037861]
    q32: [0.039485589855037861, 0.0041894806529084103, 0.14772342194499843, -0.6820585790737782, -1.0598305773492818, -0.74553514692740941]
    q41: [0.3260777054975838, 0.34477126798542967, 9.7224135751743102e-17, 1.2440372896323909e-16, 2.7986646203639887e-16, 0.035963305677502187]
    q42: [0.035963305677502187, 0.16184599308516498, 0.029947947280581092, 1.8, 1.2074307748780226, 0.3260777054975838]
properties:
  dtheta_plus: 0.98816463218644401
  step_length: 0.50000000000000011
  step_duration: 0.93466827196651792
  speed: 0.5349491525458685
  max_abs_torque: 26.473584761812688
  min_normal_force_mg: 0.56679071397467118
  max_friction_ratio: 0.500000002256758
  swing_clearance_mid: 0.088097398490286805
  cost_of_transport: 0.1321432791653244
  torque_cost: 300.4667315173466
  zero_dynamics_eigenvalue: 0.55504980506168022
  impact_friction_ratio: 0.44668719699807558
  liftoff_velocity: 0.44872103728979784
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 300.466
  max_constraint_violation: 1.80036e-06
  feasible: true
  evaluations: 3134
  seconds: 0.490762
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.80036e-06
  constraint.eigenvalue: -0.34495
  constraint.phase_velocity: -4.27738
  constraint.torque_q31: -0.975602
  constraint.torque_q32: -0.968851
  constraint.torque_q41: -0.991502
  constraint.torque_q42: -0.997301
  constraint.normal_force: -0.36679
  constraint.friction+: 2.11406e-07
  constraint.friction-: -0.262847
  constraint.torso: -0.474741
  constraint.reach: -0.4
  constraint.clearance: -0.0487475
  constraint.clearance_mid: -0.761948
  constraint.swing_descent: -3.4282
  constraint.impact_friction+: -0.864373
  constraint.impact_friction-: -0.0486773
  constraint.liftoff: -0.30171
  constraint.speed_min: -0.783177
