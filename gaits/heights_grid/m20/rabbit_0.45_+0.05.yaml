format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33911173506205722
  theta_minus: 0.2454498590682945
bezier:
  degree: 5
  coefficients:
    q31: [-0.95022267144306016, -1.0625386624847841, -0.36769462843519379, 0.32017958301350985, -0.19062106810174187, -0.13213507802668462]
    q32: [-0.13213507802668462, -0.32889810120759722, 0.034341312665369356, -0.75875836503842153, -1.5, -0.95022267144306016]
    q41: [0.5585441689723617, 0.62309910075356145, 1.8881926111294855e-16, 3.5297173166176979e-15, 6.1306571832195431e-16, 0.091492170400314141]
    q42: [0.091492170400314141, 0.29646167117237132, 1.8, 1.7999999999999994, 1.7999999999999994, 0.5585441689723617]
properties:
  dtheta_plus: 0.69393721739304304
  step_length: 0.45000000000000012
  step_height: 0.050000000000000003
  step_duration: 1.3308179958500002
  speed: 0.33813789819740364
  max_abs_torque: 64.985630115598923
  min_normal_force_mg: 1.0883837029698791
  max_friction_ratio: 0.34877903736673421
  swing_clearance_mid: 0.23689310041958556
  cost_of_transport: 0.37881863478854005
  torque_cost: 2725.7151808999624
  zero_dynamics_eigenvalue: 0.5797476394905593
  impact_friction_ratio: 0.26891918981509089
  liftoff_velocity: 0.27760284418152387
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2725.71
  max_constraint_violation: 2.45926e-06
  feasible: true
  evaluations: 1328
  seconds: 0.239275
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -2.45926e-06
  constraint.eigenvalue: -0.320252
  constraint.phase_velocity: -0.272228
  constraint.torque_q31: -0.814133
  constraint.torque_q32: -0.924528
  constraint.torque_q41: -0.87942
  constraint.torque_q42: -0.978307
  constraint.normal_force: -0.888382
  constraint.friction+: -0.164586
  constraint.friction-: -0.461848
  constraint.torso: -0.354482
  constraint.reach: -0.4
  constraint.clearance: -7.81147e-11
  constraint.corner_current_back: -4.3426
  constraint.corner_target_near: -4.32154e-12
  constraint.clearance_mid: -3.73786
  constraint.swing_descent: -10.8474
  constraint.impact_friction+: -0.742539
  constraint.impact_friction-: -0.223153
  constraint.liftoff: -0.252152
  constraint.speed_min: -0.127155
