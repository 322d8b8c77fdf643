format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13504867909906737
  theta_minus: 0.45875197619133595
bezier:
  degree: 5
  coefficients:
    q31: [0.22246879402719394, -0.18132761602159775, 0.35413020138318746, -0.040784594219647627, 0.65294548448063372, 0.25875197619133611]
    q32: [0.25875197619133611, -0.75236353944742129, -0.030834405984119583, -0.73885800950030567, 0.24686848507996983, 0.22246879402719394]
    q41: [0.084965053747477412, -0.60853438515495673, 0.7135929641944122, 0.80961288741811543, 0.79700082659572069, 1.2]
    q42: [1.2, 1.6784840634968257, 0.76998948924751054, 1.2824164063641172, 0.58045527828024246, 0.084965053747477412]
properties:
  dtheta_plus: 0.27800681791254794
  step_length: 0.40000000000000013
  step_height: -0.20000000000000001
  step_duration: 1.2969129588948369
  speed: 0.30842470749992329
  max_abs_torque: 121.15107642760717
  min_normal_force_mg: 0.98147750441310733
  max_friction_ratio: 0.12039569531658284
  swing_clearance_mid: 0.067499546617337758
  cost_of_transport: 0.77731350795387444
  torque_cost: 8039.4001934276275
  zero_dynamics_eigenvalue: 0.44813270654718801
  impact_friction_ratio: 0.094052366921099168
  liftoff_velocity: 0.35075574524227521
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8039.4
  max_constraint_violation: 6.88256e-07
  feasible: true
  evaluations: 4475
  seconds: 1.08216
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: 3.37204e-07
  constraint.eigenvalue: -0.451867
  constraint.phase_velocity: -4.96779e-06
  constraint.torque_q31: -0.520962
  constraint.torque_q32: -0.981026
  constraint.torque_q41: -0.348931
  constraint.torque_q42: -0.998263
  constraint.normal_force: -0.783028
  constraint.friction+: -0.405008
  constraint.friction-: -0.454636
  constraint.torso: -0.185296
  constraint.contact_pull: 6.88256e-07
  constraint.reach: -0.4
  constraint.clearance: -1.31866e-09
  constraint.corner_previous_front: -0.0139846
  constraint.corner_current_front: -2.03937
  constraint.clearance_mid: -0.349991
  constraint.swing_descent: -9.85415
  constraint.touchdown_forward: -4.69713e-11
  constraint.impact_friction+: -0.591442
  constraint.impact_friction-: -0.404164
  constraint.liftoff: -0.327392
  constraint.speed_min: -0.0280798
