format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20322152280027642
  theta_minus: 0.65941871698624044
bezier:
  degree: 5
  coefficients:
    q31: [-0.24887380146913046, -0.047148830403278663, 0.18908724735556737, 0.29273509989698221, 0.48864660298049722, 0.63000456723973119]
    q32: [0.63000456723973119, 0.50766261557436532, 0.041379127496434742, -0.6528669531878305, -0.58888263196697543, -0.24887380146913046]
    q41: [0.16331879467475868, 0.035748275851307243, 0, 1.6229151269392394e-16, 0, 0.13084253683006902]
    q42: [0.13084253683006902, 0.5418667743834561, 1.7999999999999998, 1.8, 1.2668103966921123, 0.16331879467475868]
properties:
  dtheta_plus: 1.3238736370375079
  step_length: 0.65000000000000013
  step_height: -0.14999999999999999
  step_duration: 0.64127080274836989
  speed: 1.0136123416413447
  max_abs_torque: 26.216908009242825
  min_normal_force_mg: 0.19999912854260524
  max_friction_ratio: 0.6000489754448467
  swing_clearance_mid: 0.24779598377547052
  cost_of_transport: 0.14595980723340718
  torque_cost: 94.201498988709886
  zero_dynamics_eigenvalue: 0.33141468384733186
  impact_friction_ratio: 0.35750179476369826
  liftoff_velocity: 0.75144023048849218
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:16:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.2015
  max_constraint_violation: 9.81738e-06
  feasible: true
  evaluations: 444
  seconds: 0.0710091
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 4.48021e-07
  constraint.eigenvalue: -0.568585
  constraint.phase_velocity: -23.4603
  constraint.torque_q31: -0.994085
  constraint.torque_q32: -0.996076
  constraint.torque_q41: -0.999306
  constraint.torque_q42: -0.969452
  constraint.normal_force: 7.83292e-07
  constraint.friction+: 9.81738e-06
  constraint.friction-: -0.240009
  constraint.clearance: 7.71144e-07
  constraint.corner_previous_front: -0.219767
  constraint.corner_current_front: -3.53849
  constraint.clearance_mid: -3.95592
  constraint.swing_descent: -3.79702
  constraint.impact_friction+: -0.901617
  constraint.impact_friction-: -0.228345
  constraint.liftoff: -0.283453
