format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55858353067409539
  theta_minus: 0.31791218280193112
bezier:
  degree: 5
  coefficients:
    q31: [-1.5718764305623816, -2.3021327647487952, -0.26360632448528976, -0.32587582087547468, -0.50448276956555715, -0.095380717086355205]
    q32: [-0.095380717086355205, 0.37210046956569609, 1.1059190860749459, -1.5, -1.5, -1.5718764305623816]
    q41: [1.2, 1.7488863672372248, 3.5276772822334657e-13, 3.4288349069766522e-13, 1.3286974730008543, 0]
    q42: [0, -1.7707763788258732, 1.7999999999999627, 1.7999999999999756, 1.7089649427425917, 1.2]
properties:
  dtheta_plus: 0.42598923772982383
  step_length: 0.59999999999999998
  step_height: 0.20000000000000001
  step_duration: 761090.82870851248
  speed: 7.8834217595045009e-07
  max_abs_torque: 99.323962869144495
  min_normal_force_mg: 0.80227552426853777
  max_friction_ratio: 0.34705120011660462
  swing_clearance_mid: 0.18569750860474388
  cost_of_transport: 0.79718460621067189
  torque_cost: 4244452235.7940316
  zero_dynamics_eigenvalue: 0.38134159350711516
  impact_friction_ratio: 0.24677476564447104
  liftoff_velocity: 0.023161814019790616
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.10202e+09
  max_constraint_violation: 18.8326
  feasible: false
  evaluations: 761
  seconds: 0.139213
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.41931
  constraint.eigenvalue: -0.518658
  constraint.phase_velocity: 18.8326
  constraint.torque_q31: -0.401757
  constraint.torque_q32: -0.927216
  constraint.torque_q41: 0.00108238
  constraint.torque_q42: -0.977448
  constraint.normal_force: -0.0993007
  constraint.friction+: -0.299317
  constraint.friction-: 1.61128e-05
  constraint.torso: 0.00956086
  constraint.clearance: 0.0996469
  constraint.corner_current_back: -3.45618
  constraint.corner_target_near: 6.11416e-05
  constraint.clearance_mid: -2.71395
  constraint.swing_descent: -9.1413
  constraint.impact_friction+: -0.725025
  constraint.impact_friction-: -0.24585
  constraint.liftoff: -0.0402953
  constraint.speed_min: 0.999996
