format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12803448961490521
  theta_minus: 0.4064841392459359
bezier:
  degree: 5
  coefficients:
    q31: [-0.10405483360102728, 0.088660333964992802, -0.019900861572679659, 0.1870127344302307, 0.16245381128504088, 0.14271452150753777]
    q32: [0.14271452150753777, -0.010211542416569658, -0.65573561888651022, -0.70064886222926437, -0.39117131644357822, -0.10405483360102728]
    q41: [0.1082328421644909, -0.076940260283916054, 3.2135635925440104e-19, 0, 0.37362764889338979, 0.6837313896690429]
    q42: [0.6837313896690429, 1.1384612867964068, 1.8, 1.8, 0.96107746457779442, 0.1082328421644909]
properties:
  dtheta_plus: 0.84170982838009289
  step_length: 0.39999999999999986
  step_height: -0.10000000000000001
  step_duration: 0.61133949605455251
  speed: 0.65430092866812928
  max_abs_torque: 14.433123368585093
  min_normal_force_mg: 0.19020478430838303
  max_friction_ratio: 0.28807792109340469
  swing_clearance_mid: 0.2209610643234273
  cost_of_transport: 0.20338370429373201
  torque_cost: 121.39494676622907
  zero_dynamics_eigenvalue: 0.36332450066178545
  impact_friction_ratio: 0.1937781064795909
  liftoff_velocity: 0.74868806909758778
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 121.394
  max_constraint_violation: 7.56785e-06
  feasible: true
  evaluations: 663
  seconds: 0.113942
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -7.56785e-06
  constraint.eigenvalue: -0.536675
  constraint.phase_velocity: -7.90678
  constraint.torque_q31: -0.998414
  constraint.torque_q32: -0.993184
  constraint.torque_q41: -0.990742
  constraint.torque_q42: -0.992349
  constraint.normal_force: 4.50225e-06
  constraint.friction+: -0.0589985
  constraint.friction-: -0.133684
  constraint.torso: -0.86984
  constraint.clearance: -1.12257e-07
  constraint.corner_previous_front: -0.195776
  constraint.corner_current_front: -3.31898
  constraint.clearance_mid: -3.41922
  constraint.swing_descent: -5.66468
  constraint.impact_friction+: -0.681108
  constraint.impact_friction-: -0.30063
  constraint.liftoff: -0.406717
  constraint.speed_min: -1.18102
