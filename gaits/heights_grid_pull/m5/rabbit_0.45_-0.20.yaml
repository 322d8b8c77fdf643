format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18200152838960454
  theta_minus: 0.48096601226493102
bezier:
  degree: 5
  coefficients:
    q31: [0.15776726581797096, -0.45709098547564619, 0.7535127737295817, 0.29565802403923763, 0.61187769960392546, 0.28096601226493118]
    q32: [0.28096601226493118, -0.73832441081228883, -0.53938801021416904, -0.49692558407749199, 0.15875737591760733, 0.15776726581797096]
    q41: [0.12046241158484909, -0.33200059343175486, 0.2049204256029801, 0.74758002401429446, 0.88046668978449061, 1.2]
    q42: [1.2, 1.5262652496075166, 1.7554308819867042, 1.2233434708652167, 0.60792060449939833, 0.12046241158484909]
properties:
  dtheta_plus: 0.33327519731851996
  step_length: 0.45000000000000001
  step_height: -0.20000000000000001
  step_duration: 1.4667310319150104
  speed: 0.30680471757147304
  max_abs_torque: 96.822573160837109
  min_normal_force_mg: 0.91986817483633965
  max_friction_ratio: 0.090578956606866295
  swing_clearance_mid: 0.14767847265401757
  cost_of_transport: 0.59757452367696684
  torque_cost: 5474.5058789270679
  zero_dynamics_eigenvalue: 0.46216556897961458
  impact_friction_ratio: 0.12283681541123438
  liftoff_velocity: 0.32954107070085781
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5474.5
  max_constraint_violation: 8.38017e-06
  feasible: true
  evaluations: 2253
  seconds: 0.567346
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: -6.38299e-06
  constraint.eigenvalue: -0.437834
  constraint.phase_velocity: -0.000530094
  constraint.torque_q31: -0.731893
  constraint.torque_q32: -0.994222
  constraint.torque_q41: -0.58335
  constraint.torque_q42: -0.998038
  constraint.normal_force: -0.720006
  constraint.friction+: -0.392234
  constraint.friction-: -0.416082
  constraint.torso: -0.078898
  constraint.contact_pull: 8.38017e-06
  constraint.reach: -0.4
  constraint.clearance: 9.451e-11
  constraint.corner_previous_front: -8.1224e-10
  constraint.corner_current_front: -3.59819
  constraint.clearance_mid: -1.95357
  constraint.swing_descent: -8.39392
  constraint.touchdown_forward: -3.50562e-10
  constraint.impact_friction+: -0.61819
  constraint.impact_friction-: -0.37435
  constraint.liftoff: -0.258871
  constraint.speed_min: -0.0227949
