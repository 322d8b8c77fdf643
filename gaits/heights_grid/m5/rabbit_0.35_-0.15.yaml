format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.09533362923472917
  theta_minus: 0.40207631224380347
bezier:
  degree: 5
  coefficients:
    q31: [-0.052183107797596051, 0.16490196205713059, -0.00078549932302141631, 0.18314103694165362, 0.061092039220993079, 0.010506229664903055]
    q32: [0.010506229664903055, -0.092810767775096892, -0.74169591675270274, -0.51380886777996426, -0.29632035994697431, -0.052183107797596051]
    q41: [0.13990814514978253, -0.11818643499330037, 0, 0.28201606572596988, 0.70800739617915931, 1.0093493531818496]
    q42: [1.0093493531818496, 1.3503490627445487, 1.8, 1.8, 0.94866770782706489, 0.13990814514978253]
properties:
  dtheta_plus: 0.69282373992011603
  step_length: 0.34999999999999998
  step_height: -0.14999999999999999
  step_duration: 0.62925088020193676
  speed: 0.55621694146487222
  max_abs_torque: 14.376361319600456
  min_normal_force_mg: 0.19939483813776129
  max_friction_ratio: 0.22606793544140513
  swing_clearance_mid: 0.22563499803619985
  cost_of_transport: 0.28260724711242374
  torque_cost: 189.31022316237741
  zero_dynamics_eigenvalue: 0.27046665359173655
  impact_friction_ratio: 0.16279070494370187
  liftoff_velocity: 0.67539726758156904
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 189.31
  max_constraint_violation: 1.85409e-06
  feasible: true
  evaluations: 936
  seconds: 0.231531
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 3.73484e-07
  constraint.eigenvalue: -0.629533
  constraint.phase_velocity: -5.12661
  constraint.torque_q31: -0.997397
  constraint.torque_q32: -0.991339
  constraint.torque_q41: -0.994084
  constraint.torque_q42: -0.990827
  constraint.normal_force: 1.85409e-06
  constraint.friction+: -0.0846881
  constraint.friction-: -0.106917
  constraint.torso: -0.811492
  constraint.clearance: -1.19739e-09
  constraint.corner_previous_front: -0.147101
  constraint.corner_current_front: -3.29155
  constraint.clearance_mid: -3.5127
  constraint.swing_descent: -8.16612
  constraint.impact_friction+: -0.654179
  constraint.impact_friction-: -0.332828
  constraint.liftoff: -0.357871
  constraint.speed_min: -0.854056
