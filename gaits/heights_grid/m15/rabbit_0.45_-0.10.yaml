format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14843775663189285
  theta_minus: 0.44849110902551437
bezier:
  degree: 5
  coefficients:
    q31: [-0.14498369059345653, 0.071240846861671592, 0.050678228481295294, 0.15485243044250491, 0.19646775513641343, 0.21764217910792125]
    q32: [0.21764217910792125, 0.093328261910455609, -0.44733103489564741, -0.7866787087632634, -0.46260123150273347, -0.14498369059345653]
    q41: [0.12134071067656446, -0.067478681178945621, 0, 5.0780108261373036e-17, 0.30885254111163868, 0.58994670258862336]
    q42: [0.58994670258862336, 1.0223773666277083, 1.8, 1.8, 1.017348332833041, 0.12134071067656446]
properties:
  dtheta_plus: 0.97758189337061896
  step_length: 0.4499999999999999
  step_height: -0.10000000000000001
  step_duration: 0.61147731922245119
  speed: 0.73592263499194976
  max_abs_torque: 17.760747112047703
  min_normal_force_mg: 0.18947123856611009
  max_friction_ratio: 0.33349362090956708
  swing_clearance_mid: 0.22330249420770434
  cost_of_transport: 0.17424272185185577
  torque_cost: 94.598634558761745
  zero_dynamics_eigenvalue: 0.36556426301725881
  impact_friction_ratio: 0.22791726896617037
  liftoff_velocity: 0.76673800006226434
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.5982
  max_constraint_violation: 5.76937e-06
  feasible: true
  evaluations: 629
  seconds: 0.0992109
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
  constraint.periodicity: -5.76937e-06
  constraint.eigenvalue: -0.534436
  constraint.phase_velocity: -11.0196
  constraint.torque_q31: -0.998298
  constraint.torque_q32: -0.992174
  constraint.torque_q41: -0.99511
  constraint.torque_q42: -0.98598
  constraint.normal_force: 5.56551e-06
  constraint.friction+: -0.0473592
  constraint.friction-: -0.148845
  constraint.torso: -0.893126
  constraint.reach: -0.4
  constraint.clearance: -1.53237e-08
  constraint.corner_previous_front: -0.221676
  constraint.corner_current_front: -3.35729
  constraint.clearance_mid: -3.46605
  constraint.swing_descent: -4.87786
  constraint.impact_friction+: -0.709717
  constraint.impact_friction-: -0.26528
  constraint.liftoff: -0.375325
  constraint.speed_min: -1.45309
