format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47367842922837478
  theta_minus: 0.061896520683119349
bezier:
  degree: 5
  coefficients:
    q31: [-1.2079962306270751, -1.7768257654564432, -0.23675603216606797, 0.20942642804709416, 0.29727643128446368, -0.23782604879639746]
    q32: [-0.23782604879639746, -0.89733185199397525, 1.4999999999998306, -1.1577143354852808, -1.4999999999997724, -1.2079962306270751]
    q41: [1.2000012, 1.3926927180933946, 0, 0, 0, 0.33081073616163265]
    q42: [0.33081073616163265, 0.69839845107630238, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.20000000000000001
  step_duration: 535574.94991149311
  speed: 6.5350330529431864e-07
  max_abs_torque: 82.730629950676757
  min_normal_force_mg: 0.3707236934931436
  max_friction_ratio: 0.68812420143205133
  swing_clearance_mid: 0.25661042253974947
  cost_of_transport: 1.3665259350041481
  torque_cost: 4920707384.5463724
  zero_dynamics_eigenvalue: 0.47878063169378365
  impact_friction_ratio: 0.21102633139935481
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.34039e+09
  max_constraint_violation: 107.016
  feasible: false
  evaluations: 434
  seconds: 0.136529
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.63035
  constraint.eigenvalue: -0.421219
  constraint.phase_velocity: 107.016
  constraint.torque_q31: -0.700542
  constraint.torque_q32: -0.836444
  constraint.torque_q41: -0.52527
  constraint.torque_q42: -0.984071
  constraint.normal_force: -0.170724
  constraint.friction+: -0.230924
  constraint.friction-: 0.104382
  constraint.torso: -0.457172
  constraint.contact_pull: -0.370724
  constraint.reach: -0.0563757
  constraint.clearance: 0.246904
  constraint.corner_current_back: -4.82739
  constraint.corner_target_near: -1.9891
  constraint.clearance_mid: -4.13221
  constraint.swing_descent: -25.9589
  constraint.touchdown_forward: -12.1956
  constraint.impact_friction+: -0.282747
  constraint.impact_friction-: -0.695704
  constraint.liftoff: -0.183993
  constraint.speed_min: 0.999998
