format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33557940619866689
  theta_minus: 0.37092630732635756
bezier:
  degree: 5
  coefficients:
    q31: [-0.864313508868364, -0.98155817435675008, -0.50580388172408675, 0.19923489736139083, -0.11275160920698765, -0.0058526280560202704]
    q32: [-0.0058526280560202704, -0.10829546122056773, -0.42368843254520011, -0.44104727217876566, -1.1050747696925045, -0.864313508868364]
    q41: [0.32276477880395676, 0.51240297360411224, 0, 7.3268349937496979e-20, 3.0493186101154812e-20, 0.018854444229318187]
    q42: [0.018854444229318187, 0.14096075920127957, 1.5620614139053266, 1.4778861408766446, 1.1050944411524974, 0.32276477880395676]
properties:
  dtheta_plus: 0.96098350551647838
  step_length: 0.55000000000000004
  step_duration: 1.0159655239918068
  speed: 0.54135695258536698
  max_abs_torque: 34.177886503348724
  min_normal_force_mg: 0.50467594454590736
  max_friction_ratio: 0.49999996068367464
  swing_clearance_mid: 0.17110980283077787
  cost_of_transport: 0.12459797881393095
  torque_cost: 455.3218077686264
  zero_dynamics_eigenvalue: 0.5244569528972749
  impact_friction_ratio: 0.46708163768965705
  liftoff_velocity: 0.41579018890174663
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 455.32
  max_constraint_violation: 2.02163e-06
  feasible: true
  evaluations: 2448
  seconds: 0.423516
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.02163e-06
  constraint.eigenvalue: -0.375543
  constraint.phase_velocity: -4.52308
  constraint.torque_q31: -0.958795
  constraint.torque_q32: -0.948083
  constraint.torque_q41: -0.995421
  constraint.torque_q42: -0.995696
  constraint.normal_force: -0.304675
  constraint.friction+: 1.28654e-07
  constraint.friction-: -0.267807
  constraint.torso: -0.280597
  constraint.clearance: -0.0533999
  constraint.clearance_mid: -2.4222
  constraint.swing_descent: -2.95624
  constraint.impact_friction+: -0.876214
  constraint.impact_friction-: -0.0298253
  constraint.liftoff: -0.27171
  constraint.speed_min: -0.80454
