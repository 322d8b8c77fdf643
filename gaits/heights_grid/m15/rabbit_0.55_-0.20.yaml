format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12945018055146407
  theta_minus: 0.64678820626964928
bezier:
  degree: 5
  coefficients:
    q31: [-0.088085354459802034, 0.14745263941690212, -0.018468671583001656, 0.32258796391112576, 0.30181379365912592, 0.36475063320657253]
    q32: [0.36475063320657253, 0.26881043196919002, -0.65445734396178146, -0.48969138005009405, -0.43507073813182107, -0.088085354459802034]
    q41: [0.12197631296442517, -0.10432931717328035, 0, 0.1830266764464713, 0.54047560270234984, 0.7687811112739027]
    q42: [0.7687811112739027, 1.1027241973392903, 1.8, 1.8, 1.2627524884143584, 0.12197631296442517]
properties:
  dtheta_plus: 1.0279253115741656
  step_length: 0.55000000000000016
  step_height: -0.20000000000000001
  step_duration: 0.62872128060909305
  speed: 0.87479144887090632
  max_abs_torque: 39.759262574241596
  min_normal_force_mg: 0.19912942933909403
  max_friction_ratio: 0.33873055698810978
  swing_clearance_mid: 0.23641995545347785
  cost_of_transport: 0.26839466195024503
  torque_cost: 218.95661607598177
  zero_dynamics_eigenvalue: 0.25898720105285533
  impact_friction_ratio: 0.20580086602473854
  liftoff_velocity: 0.71429375899038683
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 218.956
  max_constraint_violation: 7.13715e-06
  feasible: true
  evaluations: 674
  seconds: 0.109316
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -7.13715e-06
  constraint.eigenvalue: -0.641013
  constraint.phase_velocity: -14.5507
  constraint.torque_q31: -0.994486
  constraint.torque_q32: -0.985023
  constraint.torque_q41: -0.991246
  constraint.torque_q42: -0.929742
  constraint.normal_force: 5.01874e-06
  constraint.friction+: -0.0724848
  constraint.friction-: -0.106951
  constraint.torso: -0.829412
  constraint.reach: -0.4
  constraint.clearance: -3.79663e-08
  constraint.corner_previous_front: -0.00249412
  constraint.corner_current_front: -3.93364
  constraint.clearance_mid: -3.7284
  constraint.swing_descent: -5.37768
  constraint.impact_friction+: -0.691313
  constraint.impact_friction-: -0.28816
  constraint.liftoff: -0.257382
  constraint.speed_min: -1.91599
