format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14033455657361035
  theta_minus: 0.26543786958048915
bezier:
  degree: 5
  coefficients:
    q31: [-0.013650399211149716, -0.31408810294848177, 0.31246503145578219, -0.13986428404052634, 0.22290947021869278, -0.048231922985647463]
    q32: [-0.048231922985647463, -0.67912454455702997, -0.39913630159105784, -1.1054953633218412, 0.01811866211964959, -0.013650399211149716]
    q41: [0.037788544330357811, -0.0059830795476889589, 0, 0.40624936274359935, 0.51640878129078593, 0.91849644418755239]
    q42: [0.91849644418755239, 1.4900294628516, 0.47228811797028114, 1.6741332354527048, 0.18178427659776858, 0.037788544330357811]
properties:
  dtheta_plus: 0.2593993683991912
  step_length: 0.30000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.99999827492328197
  speed: 0.30000051752390822
  max_abs_torque: 87.795519456182177
  min_normal_force_mg: 1.1608291073218266
  max_friction_ratio: 0.15443356376863865
  swing_clearance_mid: 0.096098427329416203
  cost_of_transport: 0.60064154511764989
  torque_cost: 4308.6407678885898
  zero_dynamics_eigenvalue: 0.53912179381035552
  impact_friction_ratio: 0.11934619192103436
  liftoff_velocity: 0.37772572976206997
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4308.64
  max_constraint_violation: 7.50509e-07
  feasible: true
  evaluations: 3936
  seconds: 0.644575
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: 3.42519e-07
  constraint.eigenvalue: -0.360878
  constraint.phase_velocity: -0.6822
  constraint.torque_q31: -0.951598
  constraint.torque_q32: -0.974576
  constraint.torque_q41: -0.65742
  constraint.torque_q42: -0.99916
  constraint.normal_force: -0.962752
  constraint.friction+: -0.466329
  constraint.friction-: -0.643887
  constraint.torso: -0.694376
  constraint.contact_pull: 7.50509e-07
  constraint.reach: -0.4
  constraint.clearance: -1.40268e-09
  constraint.corner_previous_front: 1.6568e-07
  constraint.corner_current_front: -1.76558
  constraint.clearance_mid: -0.921969
  constraint.swing_descent: -10.1459
  constraint.touchdown_forward: -1.49092e-11
  constraint.impact_friction+: -0.614982
  constraint.impact_friction-: -0.377972
  constraint.liftoff: -0.549207
  constraint.speed_min: -4.29512e-07
