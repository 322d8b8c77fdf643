format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20494811126233525
  theta_minus: 0.65784791650146168
bezier:
  degree: 5
  coefficients:
    q31: [-0.24215923092431396, -0.028097370523751636, 0.15948597338420303, 0.24546008567687175, 0.46437411788401028, 0.61642887858230966]
    q32: [0.61642887858230966, 0.48153707116179012, -0.024277684424003063, -0.72542377488994225, -0.62073100297105532, -0.24215923092431396]
    q41: [0.14818413463038491, -0.00035025452508918864, 4.5692133548449164e-18, 0, 0.014357384914378317, 0.15659997114473162]
    q42: [0.15659997114473162, 0.59541276130710097, 1.7999999999999996, 1.8, 1.2939157273228818, 0.14818413463038491]
properties:
  dtheta_plus: 1.29236858563219
  step_length: 0.65000000000000002
  step_height: -0.14999999999999999
  step_duration: 0.64975450834376891
  speed: 1.0003778221668009
  max_abs_torque: 28.58016339798003
  min_normal_force_mg: 0.19999971793827409
  max_friction_ratio: 0.50004914281538371
  swing_clearance_mid: 0.24501017358072447
  cost_of_transport: 0.15890470583679575
  torque_cost: 101.95048294814798
  zero_dynamics_eigenvalue: 0.32762731155907765
  impact_friction_ratio: 0.33207223495244859
  liftoff_velocity: 0.75176882325067984
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 101.951
  max_constraint_violation: 9.89781e-06
  feasible: true
  evaluations: 512
  seconds: 0.0828746
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: 8.82401e-07
  constraint.eigenvalue: -0.572373
  constraint.phase_velocity: -22.2475
  constraint.torque_q31: -0.993444
  constraint.torque_q32: -0.995409
  constraint.torque_q41: -0.999363
  constraint.torque_q42: -0.963697
  constraint.normal_force: 7.07926e-08
  constraint.friction+: 9.89781e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.938532
  constraint.reach: -0.4
  constraint.clearance: 8.42108e-07
  constraint.corner_previous_front: -0.192194
  constraint.corner_current_front: -3.60478
  constraint.clearance_mid: -3.9002
  constraint.swing_descent: -3.70081
  constraint.impact_friction+: -0.789671
  constraint.impact_friction-: -0.15937
  constraint.liftoff: -0.28123
  constraint.speed_min: -2.33459
