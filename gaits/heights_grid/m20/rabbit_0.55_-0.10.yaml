format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19314646486428497
  theta_minus: 0.52584521482234847
bezier:
  degree: 5
  coefficients:
    q31: [-0.20063789359240392, 0.039215438885117471, 0.090154486210991841, 0.098213675713442139, 0.31944457290037437, 0.42525322798841675]
    q32: [0.42525322798841675, 0.29831141032239195, -0.23391219538025873, -0.9205397055624035, -0.6127491905207576, -0.20063789359240392]
    q41: [0.12395222837536095, -0.060280069426329394, 0, 4.2236900868141661e-17, 0.082556637531348773, 0.31015334458698646]
    q42: [0.31015334458698646, 0.78374968062900763, 1.8, 1.8, 1.1950960739357639, 0.12395222837536095]
properties:
  dtheta_plus: 1.1696913098771613
  step_length: 0.55000000000000016
  step_height: -0.10000000000000001
  step_duration: 0.64568345319014531
  speed: 0.85181058502057105
  max_abs_torque: 27.149149985392704
  min_normal_force_mg: 0.19999993228649177
  max_friction_ratio: 0.50004741866718594
  swing_clearance_mid: 0.22730666578921999
  cost_of_transport: 0.17321116031818951
  torque_cost: 99.378313252312765
  zero_dynamics_eigenvalue: 0.38048636644542322
  impact_friction_ratio: 0.2770756886611081
  liftoff_velocity: 0.76337197138314228
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 99.3783
  max_constraint_violation: 9.49169e-06
  feasible: true
  evaluations: 563
  seconds: 0.0959638
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 5.54512e-07
  constraint.eigenvalue: -0.519514
  constraint.phase_velocity: -14.683
  constraint.torque_q31: -0.996833
  constraint.torque_q32: -0.994046
  constraint.torque_q41: -0.999389
  constraint.torque_q42: -0.967241
  constraint.normal_force: -2.36894e-07
  constraint.friction+: 9.49169e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.909192
  constraint.clearance: 8.24373e-07
  constraint.corner_previous_front: -0.246797
  constraint.corner_current_front: -3.51709
  constraint.clearance_mid: -3.54613
  constraint.swing_descent: -3.50039
  constraint.impact_friction+: -0.748862
  constraint.impact_friction-: -0.21483
  constraint.liftoff: -0.328007
  constraint.speed_min: -1.83937
