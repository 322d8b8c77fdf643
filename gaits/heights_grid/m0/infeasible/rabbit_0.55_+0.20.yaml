format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5359093015674482
  theta_minus: 0.27046469355275882
bezier:
  degree: 5
  coefficients:
    q31: [-1.3345466983822289, -2.6223334481239235, -0.20108729484926666, -0.83583051448086387, 0.88575271415832557, -0.019542348151338207]
    q32: [-0.019542348151338207, -1.2543114679238818, 1.4999999995486348, -1.4999999999803271, -1.2800855686381261, -1.3345466983822289]
    q41: [1.2000012, 1.5451752725650207, 5.1870409009668883e-12, 1.8, 0, 0.18274048977863208]
    q42: [0.18274048977863208, 0.426841191261699, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.1530211411290916
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 790246.65067245346
  speed: 6.9598523389119385e-07
  max_abs_torque: 84.704262682884064
  min_normal_force_mg: 0.65407161015215753
  max_friction_ratio: 0.66701765963213
  swing_clearance_mid: 0.18808065677854827
  cost_of_transport: 0.92897884883526938
  torque_cost: 5950381768.7452221
  zero_dynamics_eigenvalue: 0.40771639388384417
  impact_friction_ratio: 0.16800234915198237
  liftoff_velocity: 0.029208490953396692
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 14254.8
  max_constraint_violation: 0.559757
  feasible: false
  evaluations: 629
  seconds: 0.120608
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.2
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
  constraint.periodicity: -0.559757
  constraint.eigenvalue: -0.492284
  constraint.phase_velocity: 0.000139967
  constraint.torque_q31: -0.0428467
  constraint.torque_q32: -0.610064
  constraint.torque_q41: -0.626115
  constraint.torque_q42: -0.976851
  constraint.normal_force: -0.352636
  constraint.friction+: 0.167042
  constraint.friction-: 0.0592234
  constraint.torso: 0.105444
  constraint.reach: 2.18816e-07
  constraint.clearance: 0.139798
  constraint.corner_current_back: -3.49621
  constraint.corner_target_near: -2.49601
  constraint.clearance_mid: -2.76161
  constraint.swing_descent: -21.7284
  constraint.impact_friction+: -0.327409
  constraint.impact_friction-: -0.65877
  constraint.liftoff: -0.150915
  constraint.speed_min: -0.238267
