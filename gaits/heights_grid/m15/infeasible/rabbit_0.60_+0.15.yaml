format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52558441579197279
  theta_minus: 0.31420215915409638
bezier:
  degree: 5
  coefficients:
    q31: [-1.3775706660085554, -2.2398030061034913, -0.32097846615869569, 0.081197263066404401, 0.20670508444312827, -0.11003614816893675]
    q32: [-0.11003614816893675, -0.77466372223980429, 1.4999999999997808, -1.4938849612620269, -1.5, -1.3775706660085554]
    q41: [0.98888630524297449, 1.5586209358426426, 0, 0, 3.4422432677790016e-12, 0.13339041945587582]
    q42: [0.13339041945587582, 0.37675947870324739, 1.8, 1.8, 1.8, 0.98888630524297449]
properties:
  dtheta_plus: 0.34270220439606769
  step_length: 0.60000000000000009
  step_height: 0.14999999999999999
  step_duration: 751609.40172168484
  speed: 7.9828698074505382e-07
  max_abs_torque: 72.179793168205833
  min_normal_force_mg: 0.99934139676928957
  max_friction_ratio: 0.37006597415666942
  swing_clearance_mid: 0.28708122272508196
  cost_of_transport: 0.55906753990064317
  torque_cost: 2317313294.349895
  zero_dynamics_eigenvalue: 0.38644107523501797
  impact_friction_ratio: 0.20226064089439055
  liftoff_velocity: 0.044659532089619494
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.15134e+08
  max_constraint_violation: 5.20985
  feasible: false
  evaluations: 1767
  seconds: 0.321271
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -0.486419
  constraint.eigenvalue: -0.513559
  constraint.phase_velocity: 5.20985
  constraint.torque_q31: -0.348535
  constraint.torque_q32: -0.77387
  constraint.torque_q41: -0.267937
  constraint.torque_q42: -0.967001
  constraint.normal_force: -0.633544
  constraint.friction+: -0.288029
  constraint.friction-: -0.0267528
  constraint.torso: 0.00936247
  constraint.reach: -0.4
  constraint.clearance: 0.0851171
  constraint.corner_current_back: -4.59517
  constraint.corner_target_near: -0.390072
  constraint.clearance_mid: -4.74162
  constraint.swing_descent: -12.435
  constraint.impact_friction+: -0.688322
  constraint.impact_friction-: -0.29183
  constraint.liftoff: -0.0850747
  constraint.speed_min: 0.99999
