format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13802399126342146
  theta_minus: 0.69235521396168198
bezier:
  degree: 5
  coefficients:
    q31: [-0.086043592181366951, 0.14130573273304439, 0.07241978226402121, 0.41410536127625325, 0.42225387304901763, 0.51877348999023998]
    q32: [0.51877348999023998, 0.42834331401880243, -0.37235350786890764, -0.45935179612049593, -0.43923540032146385, -0.086043592181366951]
    q41: [0.11828930327266594, -0.058540243791606203, 0, 0.044729873455128771, 0.37709364464212908, 0.56941354937965893]
    q42: [0.56941354937965893, 0.90889879299313292, 1.8, 1.8, 1.3194922735198253, 0.11828930327266594]
properties:
  dtheta_plus: 1.2129126133496682
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 0.5868752428137255
  speed: 1.0223637942594903
  max_abs_torque: 42.062804381809258
  min_normal_force_mg: 0.19658495162843861
  max_friction_ratio: 0.36684481723315499
  swing_clearance_mid: 0.24832823495945183
  cost_of_transport: 0.23591710716419589
  torque_cost: 184.59495528553364
  zero_dynamics_eigenvalue: 0.29096325174544602
  impact_friction_ratio: 0.23012187401895307
  liftoff_velocity: 0.75899196455713058
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 184.595
  max_constraint_violation: 9.53235e-06
  feasible: true
  evaluations: 613
  seconds: 0.0967609
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -9.53235e-06
  constraint.eigenvalue: -0.609037
  constraint.phase_velocity: -22.7461
  constraint.torque_q31: -0.99534
  constraint.torque_q32: -0.990106
  constraint.torque_q41: -0.986399
  constraint.torque_q42: -0.921365
  constraint.normal_force: 7.42177e-06
  constraint.friction+: -0.0558058
  constraint.friction-: -0.124415
  constraint.torso: -0.814792
  constraint.reach: -0.4
  constraint.clearance: -3.58941e-07
  constraint.corner_previous_front: -0.0197067
  constraint.corner_current_front: -3.89482
  constraint.clearance_mid: -3.96656
  constraint.swing_descent: -4.7837
  constraint.impact_friction+: -0.711525
  constraint.impact_friction-: -0.263004
  constraint.liftoff: -0.264594
  constraint.speed_min: -2.4079
