format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42981188642978607
  theta_minus: 0.35663028851588702
bezier:
  degree: 5
  coefficients:
    q31: [-1.1565533577158669, -1.6436356558295775, -0.67080244953920787, 0.55884823959673602, -0.12296828577678486, -0.1008556229511488]
    q32: [-0.1008556229511488, -0.40824704613687696, -0.33009008679707014, -1.2493422685116828, -1.5, -1.1565533577158669]
    q41: [0.55268316085281755, 1.0282193770358925, 0, 2.2387080795931158e-18, 1.8058742435461683e-17, 0.014172041214727728]
    q42: [0.014172041214727728, 0.13480893797574545, 1.8, 1.8, 1.089015213908856, 0.55268316085281755]
properties:
  dtheta_plus: 0.79545613833295437
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.3026886162260656
  speed: 0.46058589330289906
  max_abs_torque: 72.769652685350337
  min_normal_force_mg: 0.85881758168229572
  max_friction_ratio: 0.49999986339943192
  swing_clearance_mid: 0.16887544082656908
  cost_of_transport: 0.34894092633378598
  torque_cost: 2699.5040060202291
  zero_dynamics_eigenvalue: 0.44946482936244503
  impact_friction_ratio: 0.15922006798028804
  liftoff_velocity: 0.24346949270789819
provenance:
  command: rcbf gait optimize --step-length 0.6 --step-height 0.05 --speed-min 0.3 --degree 5 --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --load 10 --init gaits/heights_grid_pull/m5/rabbit_0.60_+0.05.yaml --out gaits/heights_grid_pull/m10/rabbit_0.60_+0.05.yaml
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:45:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2699.5
  max_constraint_violation: 2.98665e-06
  feasible: true
  evaluations: 323
  seconds: 0.109517
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.91575e-06
  constraint.eigenvalue: -0.450535
  constraint.phase_velocity: -2.46104
  constraint.torque_q31: -0.764644
  constraint.torque_q32: -0.978413
  constraint.torque_q41: -0.956105
  constraint.torque_q42: -0.994177
  constraint.normal_force: -0.658817
  constraint.friction+: 2.95235e-07
  constraint.friction-: -0.293879
  constraint.torso: 1.80618e-08
  constraint.contact_pull: 2.98665e-06
  constraint.reach: -0.4
  constraint.clearance: -1.10073e-08
  constraint.corner_current_back: -3.06338
  constraint.corner_target_near: -1.35518
  constraint.clearance_mid: -2.37751
  constraint.swing_descent: -9.32489
  constraint.touchdown_forward: 2.45383e-07
  constraint.impact_friction+: -0.65102
  constraint.impact_friction-: -0.336541
  constraint.liftoff: -0.181725
  constraint.speed_min: -0.535325
