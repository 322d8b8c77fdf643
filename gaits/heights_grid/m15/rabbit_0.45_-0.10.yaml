format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14843744990594548
  theta_minus: 0.4484913731932576
bezier:
  degree: 5
  coefficients:
    q31: [-0.14498244398072824, 0.071241947142126616, 0.050678843719623883, 0.15485291568270212, 0.19646985002540357, 0.21764396402863717]
    q32: [0.21764396402863717, 0.093330401452152975, -0.44733195105983614, -0.78667951010808979, -0.46259959081257285, -0.14498244398072824]
    q41: [0.12134068383141261, -0.067477671677653256, 1.9706314162099903e-17, 0, 0.30885107628843372, 0.58994551401108797]
    q42: [0.58994551401108797, 1.0223762642813705, 1.8, 1.8, 1.017347681141495, 0.12134068383141261]
properties:
  dtheta_plus: 0.9775838295732221
  step_length: 0.45000000000000001
  step_height: -0.10000000000000001
  step_duration: 0.61147625145463269
  speed: 0.73592392006966911
  max_abs_torque: 17.760768704366914
  min_normal_force_mg: 0.18947130153436173
  max_friction_ratio: 0.33349318817830781
  swing_clearance_mid: 0.22330227410226988
  cost_of_transport: 0.17424278981066282
  torque_cost: 94.598633593087698
  zero_dynamics_eigenvalue: 0.36556462933485595
  impact_friction_ratio: 0.22791696618862908
  liftoff_velocity: 0.76673864408367953
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.5982
  max_constraint_violation: 5.76938e-06
  feasible: true
  evaluations: 629
  seconds: 0.10206
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -5.76938e-06
  constraint.eigenvalue: -0.534435
  constraint.phase_velocity: -11.0196
  constraint.torque_q31: -0.998298
  constraint.torque_q32: -0.992174
  constraint.torque_q41: -0.99511
  constraint.torque_q42: -0.98598
  constraint.normal_force: 5.56596e-06
  constraint.friction+: -0.0473592
  constraint.friction-: -0.148845
  constraint.torso: -0.893124
  constraint.reach: -0.4
  constraint.clearance: -1.54744e-08
  constraint.corner_previous_front: -0.221674
  constraint.corner_current_front: -3.35729
  constraint.clearance_mid: -3.46605
  constraint.swing_descent: -4.87786
  constraint.impact_friction+: -0.709717
  constraint.impact_friction-: -0.26528
  constraint.liftoff: -0.375325
  constraint.speed_min: -1.45309
