format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40893272656411195
  theta_minus: 0.43236181157246584
bezier:
  degree: 5
  coefficients:
    q31: [-0.83498546670852303, -1.5283445607104071, 0.047390673122245382, 0.19506299566331003, 0.098521786716624218, 0.14952832136122318]
    q32: [0.14952832136122318, -0.44482929454781983, 0.32539903442392742, -1.4961980721351718, -1.1651537810885935, -0.83498546670852303]
    q41: [0.2890792539489177, 0.73611777597056727, 1.4293680984916318e-21, 0, 0, 0.002640754082580965]
    q42: [0.002640754082580965, 0.21378969063368286, 1.7914351841433147, 1.0897229268073305, 0.81179199519133938, 0.2890792539489177]
properties:
  dtheta_plus: 0.67103020765615384
  step_length: 0.65000000000000002
  step_duration: 1.4111731607052516
  speed: 0.46060966726092945
  max_abs_torque: 71.660957895478859
  min_normal_force_mg: 0.99317935085565034
  max_friction_ratio: 0.49177816487724235
  swing_clearance_mid: 0.11020839757626433
  cost_of_transport: 0.2643341781011353
  torque_cost: 2461.9743702448545
  zero_dynamics_eigenvalue: 0.46666657310143816
  impact_friction_ratio: 0.2637795661380824
  liftoff_velocity: 0.31700135685343944
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2461.97
  max_constraint_violation: 3.44047e-06
  feasible: true
  evaluations: 5389
  seconds: 1.30675
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.261e-06
  constraint.eigenvalue: -0.433333
  constraint.phase_velocity: -1.25814
  constraint.torque_q31: -0.776675
  constraint.torque_q32: -0.977974
  constraint.torque_q41: -0.98529
  constraint.torque_q42: -0.994899
  constraint.normal_force: -0.793179
  constraint.friction+: -0.00816538
  constraint.friction-: -0.359365
  constraint.torso: -0.222451
  constraint.contact_pull: 3.44047e-06
  constraint.reach: -0.374282
  constraint.clearance: -0.176322
  constraint.clearance_mid: -1.20417
  constraint.swing_descent: -7.45076
  constraint.touchdown_forward: -3.59769e-08
  constraint.impact_friction+: -0.738519
  constraint.impact_friction-: -0.228408
  constraint.liftoff: -0.216395
  constraint.speed_min: -0.535422
