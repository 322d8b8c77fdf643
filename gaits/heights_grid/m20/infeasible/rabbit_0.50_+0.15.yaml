format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42482256396344797
  theta_minus: 0.29383315904265972
bezier:
  degree: 5
  coefficients:
    q31: [-1.3201947110116441, -2.1724525504067445, -0.8926924955268063, -0.11849946937425693, 0.29893782778908551, -0.1913557758993647]
    q32: [-0.1913557758993647, -1.0277899461904274, 1.4993660951029211, -1.5, -1.4999904178682064, -1.3201947110116441]
    q41: [1.197147986268162, 1.7130024135931041, 1.3697691925864818e-05, 1.8, 0, 0.37678156205581831]
    q42: [0.37678156205581831, 0.94984295592321133, 1.7999932233968072, 1.7863134297295218, 1.8, 1.197147986268162]
properties:
  dtheta_plus: 0.44081999445462872
  step_length: 0.5
  step_height: 0.14999999999999999
  step_duration: 443171.887019146
  speed: 1.1282304104691525e-06
  max_abs_torque: 135.70251171609598
  min_normal_force_mg: 0.68715149959975852
  max_friction_ratio: 0.35991425838627933
  swing_clearance_mid: 0.23532256171163851
  cost_of_transport: 1.0818465271244824
  torque_cost: 6436817560.1469898
  zero_dynamics_eigenvalue: 0.38502448744753009
  impact_friction_ratio: 0.14335068779429536
  liftoff_velocity: 0.052550799581255192
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 27301.8
  max_constraint_violation: 0.148431
  feasible: false
  evaluations: 2468
  seconds: 0.44746
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.148431
  constraint.eigenvalue: -0.514976
  constraint.phase_velocity: -0.17436
  constraint.torque_q31: -0.386976
  constraint.torque_q32: -0.829639
  constraint.torque_q41: -0.0118091
  constraint.torque_q42: -0.97659
  constraint.normal_force: -0.402499
  constraint.friction+: -0.122691
  constraint.friction-: -0.236222
  constraint.torso: 0.0587998
  constraint.reach: -0.228697
  constraint.clearance: 0.0211056
  constraint.corner_current_back: -3.63164
  constraint.corner_target_near: -2.29182
  constraint.clearance_mid: -3.70645
  constraint.swing_descent: -17.9092
  constraint.impact_friction+: -0.35304
  constraint.impact_friction-: -0.636841
  constraint.liftoff: -0.0781882
  constraint.speed_min: -0.0389623
