format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26718936205178884
  theta_minus: 0.581946707858086
bezier:
  degree: 5
  coefficients:
    q31: [-0.44340852812103426, -0.32545906806098179, -0.0021138968190534189, 0.19227604897385295, 0.29846862491958753, 0.48807711891813765]
    q32: [0.48807711891813765, 0.40196367139202449, -0.010671407499446943, -0.68742387455879039, -0.78719318993329457, -0.44340852812103426]
    q41: [0.18604668612420702, 0.10431181826194014, 5.4039558540345568e-16, 0, 4.066735961654952e-14, 0.021347531865612928]
    q42: [0.021347531865612928, 0.2519375529885351, 1.7999999999997927, 1.8, 1.283693786829146, 0.18604668612420702]
properties:
  dtheta_plus: 1.1902465837042506
  step_length: 0.65000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.78422634236103994
  speed: 0.82884234421795899
  max_abs_torque: 19.251910435003182
  min_normal_force_mg: 0.3553965807234461
  max_friction_ratio: 0.50002182786445715
  swing_clearance_mid: 0.24613525883994058
  cost_of_transport: 0.14146570713170389
  torque_cost: 137.58153937891603
  zero_dynamics_eigenvalue: 0.38024277640585219
  impact_friction_ratio: 0.43278619064402968
  liftoff_velocity: 0.65234152449925809
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 137.582
  max_constraint_violation: 7.81116e-06
  feasible: true
  evaluations: 546
  seconds: 0.0883462
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 8.03713e-07
  constraint.eigenvalue: -0.519757
  constraint.phase_velocity: -13.4064
  constraint.torque_q31: -0.988519
  constraint.torque_q32: -0.991189
  constraint.torque_q41: -0.99859
  constraint.torque_q42: -0.983527
  constraint.normal_force: -0.155397
  constraint.friction+: 7.81116e-06
  constraint.friction-: -0.288998
  constraint.torso: -0.803411
  constraint.reach: -0.4
  constraint.clearance: 1.14398e-06
  constraint.corner_previous_front: -0.552251
  constraint.corner_current_front: -3.30804
  constraint.clearance_mid: -3.92271
  constraint.swing_descent: -2.8015
  constraint.impact_friction+: -0.856054
  constraint.impact_friction-: -0.0616847
  constraint.liftoff: -0.280737
  constraint.speed_min: -1.7628
