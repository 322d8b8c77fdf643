format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5232369940309245
  theta_minus: 0.3158135031176712
bezier:
  degree: 5
  coefficients:
    q31: [-1.4400135865649426, -2.2401067171664648, -0.27584900736751, -0.10191018660289754, 0.12642265039861958, -0.14809475174643066]
    q32: [-0.14809475174643066, -0.71896599597619648, 1.3938488147500665, -0.80372740414702259, -1.5, -1.4400135865649426]
    q41: [0.99018241661044382, 1.5480877416732546, 2.6032566831368786e-09, 2.466625152394708e-09, 1.3693559463429095e-09, 0.084445741270611316]
    q42: [0.084445741270611316, 0.24842470524642224, 1.7999999997940035, 1.7999999994640461, 1.7999999995355844, 0.99018241661044382]
properties:
  dtheta_plus: 0.37286733078390066
  step_length: 0.59999999999999998
  step_height: 0.14999999999999999
  step_duration: 739765.94360829738
  speed: 8.11067345265217e-07
  max_abs_torque: 72.571247982739919
  min_normal_force_mg: 1.0098251411462458
  max_friction_ratio: 0.36232860066882749
  swing_clearance_mid: 0.36953696642749717
  cost_of_transport: 0.53658513990922418
  torque_cost: 2164217450.3491764
  zero_dynamics_eigenvalue: 0.38512634084827152
  impact_friction_ratio: 0.28995863163848296
  liftoff_velocity: 0.043294395198062149
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.42439e+08
  max_constraint_violation: 12.1584
  feasible: false
  evaluations: 1400
  seconds: 0.238156
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -0.461159
  constraint.eigenvalue: -0.514874
  constraint.phase_velocity: 12.1584
  constraint.torque_q31: -0.567704
  constraint.torque_q32: -0.811164
  constraint.torque_q41: -0.304897
  constraint.torque_q42: -0.971926
  constraint.normal_force: -0.775127
  constraint.friction+: -0.352263
  constraint.friction-: -0.0906494
  constraint.torso: 0.0576352
  constraint.reach: -0.4
  constraint.clearance: 0.10839
  constraint.corner_current_back: -4.62826
  constraint.corner_target_near: -1.61164e-09
  constraint.clearance_mid: -6.39074
  constraint.swing_descent: -10.6641
  constraint.impact_friction+: -0.758708
  constraint.impact_friction-: -0.201732
  constraint.liftoff: -0.0783511
  constraint.speed_min: 0.999994
