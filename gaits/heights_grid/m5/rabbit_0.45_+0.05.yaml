format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.328772936100513
  theta_minus: 0.25747690271127144
bezier:
  degree: 5
  coefficients:
    q31: [-0.9873629258100769, -1.0589143203490567, -0.55770054677850578, 0.41412149979632601, -0.17018159293466958, -0.14804128033630354]
    q32: [-0.14804128033630354, -0.33785019873276334, -0.51625345323860528, -0.76784175888036799, -1.5, -0.9873629258100769]
    q41: [0.6059516830774373, 0.60780947339106495, 0, 0, 0, 0.099808069753459572]
    q42: [0.099808069753459572, 0.29701540864201981, 1.8, 1.7999999999999998, 1.8, 0.6059516830774373]
properties:
  dtheta_plus: 0.75695033116433785
  step_length: 0.45000000000000007
  step_height: 0.050000000000000003
  step_duration: 1.1868708863701689
  speed: 0.37914823353384641
  max_abs_torque: 44.365283142926273
  min_normal_force_mg: 0.65926150352376545
  max_friction_ratio: 0.45074648561771719
  swing_clearance_mid: 0.21676924061043773
  cost_of_transport: 0.28465986663797982
  torque_cost: 1318.6389036017649
  zero_dynamics_eigenvalue: 0.51831559490115386
  impact_friction_ratio: 0.24049008710277792
  liftoff_velocity: 0.33680339199636311
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1318.64
  max_constraint_violation: 2.74684e-06
  feasible: true
  evaluations: 4731
  seconds: 1.1167
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -2.74684e-06
  constraint.eigenvalue: -0.381684
  constraint.phase_velocity: -1.42716
  constraint.torque_q31: -0.912558
  constraint.torque_q32: -0.943952
  constraint.torque_q41: -0.931936
  constraint.torque_q42: -0.976998
  constraint.normal_force: -0.45926
  constraint.friction+: -0.0324704
  constraint.friction-: -0.344648
  constraint.torso: -0.291508
  constraint.clearance: -1.28398e-08
  constraint.corner_current_back: -4.25994
  constraint.corner_target_near: -0.0749248
  constraint.clearance_mid: -3.33538
  constraint.swing_descent: -11.8778
  constraint.impact_friction+: -0.719963
  constraint.impact_friction-: -0.252316
  constraint.liftoff: -0.301154
  constraint.speed_min: -0.263853
