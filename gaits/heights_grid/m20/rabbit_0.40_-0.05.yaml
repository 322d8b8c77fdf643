format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16612084612728867
  theta_minus: 0.34869943892661415
bezier:
  degree: 5
  coefficients:
    q31: [-0.19326623439484811, 0.028011817802902822, 0.083993914045836615, 0.0080091563042556501, 0.17595223075952521, 0.19110170226549197]
    q32: [0.19110170226549197, 0.06166034579171295, -0.13648906477857201, -0.9582434632850928, -0.53878910162460636, -0.19326623439484811]
    q41: [0.13460713459077997, -0.064912424718089778, 2.1705219273391446e-21, 0, 0.10215558275107681, 0.39551183137790547]
    q42: [0.39551183137790547, 0.85791372210300565, 1.1868428588707627, 1.8, 0.99965360761709177, 0.13460713459077997]
properties:
  dtheta_plus: 0.94474691972741542
  step_length: 0.3999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.63305629713067257
  speed: 0.6318553370576987
  max_abs_torque: 15.121285562052284
  min_normal_force_mg: 0.20000031074430868
  max_friction_ratio: 0.45511791003107199
  swing_clearance_mid: 0.16167232510103902
  cost_of_transport: 0.15696721243404838
  torque_cost: 87.407958054070832
  zero_dynamics_eigenvalue: 0.47581023547276319
  impact_friction_ratio: 0.24629183392983853
  liftoff_velocity: 0.69124213918123845
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 87.408
  max_constraint_violation: 7.33859e-07
  feasible: true
  evaluations: 6494
  seconds: 1.11179
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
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
  constraint.periodicity: 4.09199e-07
  constraint.eigenvalue: -0.42419
  constraint.phase_velocity: -7.52826
  constraint.torque_q31: -0.998776
  constraint.torque_q32: -0.989838
  constraint.torque_q41: -0.998844
  constraint.torque_q42: -0.993841
  constraint.normal_force: -6.99117e-07
  constraint.friction+: -0.0089765
  constraint.friction-: -0.191024
  constraint.torso: -0.925156
  constraint.reach: -0.4
  constraint.clearance: 7.33859e-07
  constraint.corner_previous_front: -0.275187
  constraint.corner_current_front: -2.49867
  constraint.clearance_mid: -2.23345
  constraint.swing_descent: -4.14361
  constraint.impact_friction+: -0.724637
  constraint.impact_friction-: -0.246347
  constraint.liftoff: -0.416595
  constraint.speed_min: -1.10618
