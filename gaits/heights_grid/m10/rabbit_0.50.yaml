format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30519583116095722
  theta_minus: 0.33353414661209796
bezier:
  degree: 5
  coefficients:
    q31: [-0.64291625152524345, -0.59168915480649409, -0.23649821198355464, 0.1502846794049324, -0.041966970538329214, 0.11918773377653993]
    q32: [0.11918773377653993, 0.088966674381321525, -0.19791300669583056, -0.35251379988550469, -1.0250161218373475, -0.64291625152524345]
    q41: [0.27481420681997715, 0.28143656945154261, 0, 0, 0, 0.028066191762520773]
    q42: [0.028066191762520773, 0.15742997353814875, 1.620492219366876, 0.91723422961976186, 1.1913646920629564, 0.27481420681997715]
properties:
  dtheta_plus: 0.92998669603957185
  step_length: 0.5
  step_duration: 1.0569247075418524
  speed: 0.47307059474735652
  max_abs_torque: 34.391455863407856
  min_normal_force_mg: 0.62139221099879505
  max_friction_ratio: 0.49999975602237656
  swing_clearance_mid: 0.13173269977881402
  cost_of_transport: 0.14739255996070916
  torque_cost: 464.11347130852329
  zero_dynamics_eigenvalue: 0.58388009326481816
  impact_friction_ratio: 0.40214054561391471
  liftoff_velocity: 0.42919134614414167
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 464.112
  max_constraint_violation: 2.21539e-06
  feasible: true
  evaluations: 4743
  seconds: 0.732677
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.21539e-06
  constraint.eigenvalue: -0.31612
  constraint.phase_velocity: -2.60839
  constraint.torque_q31: -0.961463
  constraint.torque_q32: -0.947432
  constraint.torque_q41: -0.990986
  constraint.torque_q42: -0.974438
  constraint.normal_force: -0.421391
  constraint.friction+: 3.53386e-07
  constraint.friction-: -0.360743
  constraint.torso: -0.63046
  constraint.reach: -0.4
  constraint.clearance: -0.0507816
  constraint.clearance_mid: -1.63465
  constraint.swing_descent: -3.07566
  constraint.impact_friction+: -0.836997
  constraint.impact_friction-: -0.0907931
  constraint.liftoff: -0.288255
  constraint.speed_min: -0.57692
