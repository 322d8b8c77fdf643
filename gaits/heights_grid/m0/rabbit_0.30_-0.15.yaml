format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.08463878272375322
  theta_minus: 0.34614364732915764
bezier:
  degree: 5
  coefficients:
    q31: [-0.012539343867172786, 0.19143209428431254, 0.066753353754823164, 0.20113652853506378, 0.032994142363635494, -0.047264635267386584]
    q32: [-0.047264635267386584, -0.16143371632449485, -0.6611747900395244, -0.44312015128944149, -0.2234227524515234, -0.012539343867172786]
    q41: [0.15230402849027944, -0.11802523799545886, 0, 0.32099415129113573, 0.77183671647847818, 1.0833194713965288]
    q42: [1.0833194713965288, 1.4162294600803624, 1.8, 1.8, 0.88806839502167023, 0.15230402849027944]
properties:
  dtheta_plus: 0.58822483441297901
  step_length: 0.29999999999999993
  step_height: -0.14999999999999999
  step_duration: 0.6322995334081174
  speed: 0.47445867685998289
  max_abs_torque: 12.568364751461232
  min_normal_force_mg: 0.19948158958755793
  max_friction_ratio: 0.19284576882939683
  swing_clearance_mid: 0.22627121754873245
  cost_of_transport: 0.30243393272032287
  torque_cost: 191.42623011041934
  zero_dynamics_eigenvalue: 0.26151546329059411
  impact_friction_ratio: 0.15316537935051122
  liftoff_velocity: 0.64712611449915902
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 191.426
  max_constraint_violation: 3.97462e-06
  feasible: true
  evaluations: 2057
  seconds: 0.498226
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -7.03379e-08
  constraint.eigenvalue: -0.638485
  constraint.phase_velocity: -3.62641
  constraint.torque_q31: -0.997936
  constraint.torque_q32: -0.995729
  constraint.torque_q41: -0.994525
  constraint.torque_q42: -0.992979
  constraint.normal_force: 3.97462e-06
  constraint.friction+: -0.0794153
  constraint.friction-: -0.107847
  constraint.torso: -0.743844
  constraint.clearance: -8.68578e-07
  constraint.corner_previous_front: -0.234078
  constraint.corner_current_front: -2.81269
  constraint.clearance_mid: -3.52542
  constraint.swing_descent: -9.7833
  constraint.impact_friction+: -0.645636
  constraint.impact_friction-: -0.342837
  constraint.liftoff: -0.39247
  constraint.speed_min: -0.581529
