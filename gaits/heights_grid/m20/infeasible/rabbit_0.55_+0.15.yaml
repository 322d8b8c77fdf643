format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51096112280383177
  theta_minus: 0.25304652725218291
bezier:
  degree: 5
  coefficients:
    q31: [-1.3995028792124768, -2.0181082663643504, -0.63985416500690806, 0.15509693607991248, -0.0045969368537589241, -0.20718458025817457]
    q32: [-0.20718458025817457, -0.64972536757388255, 1.4999999996415723, -1.3663179682508027, -1.4999999996568083, -1.3995028792124768]
    q41: [0.92806292444585559, 1.3797074054912195, 0, 0, 0, 0.071441626649280388]
    q42: [0.071441626649280388, 0.20757009258253237, 1.8, 1.8, 1.8, 0.92806292444585559]
properties:
  dtheta_plus: 0.21726445903267821
  step_length: 0.55000000000000004
  step_height: 0.14999999999999999
  step_duration: 733447.67228667228
  speed: 7.4988308066376863e-07
  max_abs_torque: 72.691556161942216
  min_normal_force_mg: 1.1775521548694112
  max_friction_ratio: 0.33492338281831852
  swing_clearance_mid: 0.31702563004275264
  cost_of_transport: 0.57871147041518667
  torque_cost: 2825245033.8219271
  zero_dynamics_eigenvalue: 0.4356302530401856
  impact_friction_ratio: 0.38279544364813656
  liftoff_velocity: 0.027101261509213222
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8.9257e+08
  max_constraint_violation: 21.4768
  feasible: false
  evaluations: 1489
  seconds: 0.256143
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -0.513078
  constraint.eigenvalue: -0.46437
  constraint.phase_velocity: 21.4768
  constraint.torque_q31: -0.579632
  constraint.torque_q32: -0.644814
  constraint.torque_q41: -0.268018
  constraint.torque_q42: -0.949722
  constraint.normal_force: -0.990529
  constraint.friction+: -0.29138
  constraint.friction-: -0.0152429
  constraint.torso: 0.0402999
  constraint.reach: -0.4
  constraint.clearance: 0.112074
  constraint.corner_current_back: -4.53854
  constraint.corner_target_near: -9.32796e-10
  constraint.clearance_mid: -5.34051
  constraint.swing_descent: -9.61525
  constraint.impact_friction+: -0.824455
  constraint.impact_friction-: -0.109459
  constraint.liftoff: -0.0886735
  constraint.speed_min: 0.999996
