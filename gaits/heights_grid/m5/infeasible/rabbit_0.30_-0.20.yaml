format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.026770669347297313
  theta_minus: 0.43562104977541843
bezier:
  degree: 5
  coefficients:
    q31: [0.05658443477906433, 1.0075776700546839, -0.56866592854853493, 0.41169077327582765, -0.0067076330379655189, -0.028359162640539115]
    q32: [-0.028359162640539115, 0.22191466783058739, -0.8387681281321816, -0.49922303945474777, -0.33167180995507151, 0.05658443477906433]
    q41: [0.10533056691536138, -0.69941640500106561, 0.37893654152580009, 1.1327320066123841e-11, 0.80676659460762601, 1.2000012]
    q42: [1.2000012, 1.7523290840598733, 1.7999999999994649, 1.7431070122344172, 0.53717704747054695, 0.10533056691536138]
properties:
  dtheta_plus: 0.33853824520233861
  step_length: 0.29999999999999999
  step_height: -0.20000000000000001
  step_duration: 357583.11904374679
  speed: 8.3896577892788593e-07
  max_abs_torque: 66015.920101700001
  min_normal_force_mg: -1.2623370922983612
  max_friction_ratio: 6.7658828496413763
  swing_clearance_mid: 0.22740935049282979
  cost_of_transport: 9.2305383706634103
  torque_cost: 2014389672.2045588
  zero_dynamics_eigenvalue: -1.9798439178342115
  impact_friction_ratio: 0.047864536299264661
  liftoff_velocity: 0.55496332568562912
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.77574e+09
  max_constraint_violation: 82.615
  feasible: false
  evaluations: 1613
  seconds: 0.411993
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.2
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
  constraint.periodicity: 5.55802
  constraint.eigenvalue: -2.87984
  constraint.phase_velocity: 82.615
  constraint.torque_q31: 0.10729
  constraint.torque_q32: 7.06687
  constraint.torque_q41: 0.530873
  constraint.torque_q42: 0.0948742
  constraint.normal_force: 3.20213
  constraint.friction+: 0.0305981
  constraint.friction-: 3.86365
  constraint.torso: -0.609459
  constraint.clearance: 1.47853e-06
  constraint.corner_previous_front: -0.35046
  constraint.corner_current_front: -3.15136
  constraint.clearance_mid: -3.54819
  constraint.swing_descent: -11.6838
  constraint.impact_friction+: -0.451618
  constraint.impact_friction-: -0.547238
  constraint.liftoff: -0.38888
  constraint.speed_min: 0.999996
