format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25012461040842354
  theta_minus: 0.14099264923141064
bezier:
  degree: 5
  coefficients:
    q31: [-0.84582723441659868, -0.78131074676837864, -0.38955681658009428, 0.11057433031631027, -0.23158969667558219, -0.2527320745894705]
    q32: [-0.2527320745894705, -0.46145123832126156, -0.66548736106238748, -1.4954736803234132, -1.499997000001499, -0.84582723441659868]
    q41: [0.62945897230423353, 0.47130539616107886, 1.1405118640277863e-16, 1.3767636996375547e-15, 1.6562172860517263e-16, 0.22550317192964556]
    q42: [0.22550317192964556, 0.57613065614268899, 1.7999999999999994, 1.8, 1.8, 0.62945897230423353]
properties:
  dtheta_plus: 0.55894979314048876
  step_length: 0.29999999999999999
  step_height: 0.050000000000000003
  step_duration: 0.99999807962831844
  speed: 0.30000057611261083
  max_abs_torque: 45.438789194626736
  min_normal_force_mg: 0.52910704641764694
  max_friction_ratio: 0.50001741555100288
  swing_clearance_mid: 0.22059165498361022
  cost_of_transport: 0.52292280886947418
  torque_cost: 2080.3986510317859
  zero_dynamics_eigenvalue: 0.56174919135975132
  impact_friction_ratio: 0.03943858884996513
  liftoff_velocity: 0.39985884382128767
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2080.4
  max_constraint_violation: 8.70474e-06
  feasible: true
  evaluations: 1480
  seconds: 0.374135
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 9.84993e-07
  constraint.eigenvalue: -0.338251
  constraint.phase_velocity: -1.01727
  constraint.torque_q31: -0.908237
  constraint.torque_q32: -0.928956
  constraint.torque_q41: -0.920644
  constraint.torque_q42: -0.936832
  constraint.normal_force: -0.329108
  constraint.friction+: 8.70474e-06
  constraint.friction-: -0.491515
  constraint.torso: -0.482688
  constraint.clearance: 7.95204e-07
  constraint.corner_current_back: -3.77691
  constraint.corner_target_near: -1.81475
  constraint.clearance_mid: -3.41183
  constraint.swing_descent: -20.6903
  constraint.impact_friction+: -0.53902
  constraint.impact_friction-: -0.460204
  constraint.liftoff: -0.463643
  constraint.speed_min: 2.50175e-06
