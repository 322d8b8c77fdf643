format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47019072869915002
  theta_minus: 0.307536320653021
bezier:
  degree: 5
  coefficients:
    q31: [-1.0863841698665844, -1.053190882319452, -0.43678148219792307, -0.30907567018746096, -0.87826710835117894, -0.29656120366595795]
    q32: [-0.29656120366595795, 0.22689512668194678, 0.013395053566365845, -1.2965927194013724, -1.5, -1.0863841698665844]
    q41: [0.25665444633105988, 0.64849622603842016, 4.9019209085045907e-15, 7.0083828987131951e-15, 0.70825016043938871, 0.23246261263414914]
    q42: [0.23246261263414914, -0.4052823180839179, 1.7999999999998966, 1.0803508043054315, 0.43880945063886478, 0.25665444633105988]
properties:
  dtheta_plus: 1.5618003622187224
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 0.94384946945087411
  speed: 0.63569458840621718
  max_abs_torque: 149.99245725040873
  min_normal_force_mg: 1.2960331848153013
  max_friction_ratio: 0.4607057537220271
  swing_clearance_mid: 0.089813036000431778
  cost_of_transport: 0.42794066615591009
  torque_cost: 3253.9857702141544
  zero_dynamics_eigenvalue: 0.79627197192000188
  impact_friction_ratio: 0.38498687943435189
  liftoff_velocity: 0.4151816765294985
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3253.97
  max_constraint_violation: 4.43032e-06
  feasible: true
  evaluations: 749
  seconds: 0.12393
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -4.43032e-06
  constraint.eigenvalue: -0.103728
  constraint.phase_velocity: -4.8859
  constraint.torque_q31: -7.3442e-05
  constraint.torque_q32: -0.713321
  constraint.torque_q41: -0.93368
  constraint.torque_q42: -0.894488
  constraint.normal_force: -1.09893
  constraint.friction+: -0.132545
  constraint.friction-: -0.0565803
  constraint.torso: -0.10861
  constraint.clearance: -5.34428e-07
  constraint.corner_current_back: -1.10765
  constraint.corner_target_near: -7.24534e-06
  constraint.clearance_mid: -0.796261
  constraint.swing_descent: -3.69043
  constraint.impact_friction+: -0.825896
  constraint.impact_friction-: -0.107334
  constraint.liftoff: -0.185873
  constraint.speed_min: -1.11907
