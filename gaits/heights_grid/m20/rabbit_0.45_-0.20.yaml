format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10439815272924224
  theta_minus: 0.55282093281847322
bezier:
  degree: 5
  coefficients:
    q31: [-0.042112575502589664, 0.16345013677284137, -0.075900725552589712, 0.33909310497695722, 0.18378237655593277, 0.16103620041097383]
    q32: [0.16103620041097383, 0.0039122241598873175, -0.86877585953152558, -0.35694992550726545, -0.33400559202464514, -0.042112575502589664]
    q41: [0.11044801801932858, -0.16541449308919576, 0, 0.24284361984760539, 0.72435685869664257, 1.0185886372876325]
    q42: [1.0185886372876325, 1.4096988657054852, 1.8, 1.8, 1.1687589900748507, 0.11044801801932858]
properties:
  dtheta_plus: 0.72270487999640787
  step_length: 0.4499999999999999
  step_height: -0.20000000000000001
  step_duration: 0.68544230488781777
  speed: 0.65651039743403161
  max_abs_torque: 35.694585968998972
  min_normal_force_mg: 0.19912708910262839
  max_friction_ratio: 0.27634864879808146
  swing_clearance_mid: 0.23994272669027022
  cost_of_transport: 0.3493444227315155
  torque_cost: 311.22093982381784
  zero_dynamics_eigenvalue: 0.22867265668507142
  impact_friction_ratio: 0.16089922262404449
  liftoff_velocity: 0.6565522660649914
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 311.221
  max_constraint_violation: 6.36622e-06
  feasible: true
  evaluations: 715
  seconds: 0.155787
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: -2.08553e-06
  constraint.eigenvalue: -0.671327
  constraint.phase_velocity: -6.54104
  constraint.torque_q31: -0.992016
  constraint.torque_q32: -0.989878
  constraint.torque_q41: -0.98727
  constraint.torque_q42: -0.943373
  constraint.normal_force: 6.36622e-06
  constraint.friction+: -0.100851
  constraint.friction-: -0.0495731
  constraint.torso: -0.798926
  constraint.reach: -0.4
  constraint.clearance: -1.24428e-06
  constraint.corner_previous_front: -0.0565482
  constraint.corner_current_front: -3.94952
  constraint.clearance_mid: -3.79885
  constraint.swing_descent: -6.69311
  constraint.impact_friction+: -0.652507
  constraint.impact_friction-: -0.334795
  constraint.liftoff: -0.271078
  constraint.speed_min: -1.18837
