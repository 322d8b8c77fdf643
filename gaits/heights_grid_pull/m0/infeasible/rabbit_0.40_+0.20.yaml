format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53579512336342994
  theta_minus: 0.063905130557774026
bezier:
  degree: 5
  coefficients:
    q31: [-1.2453263035769553, -1.9569661200325486, -0.46036786768399568, 0.63154902641084154, 0.30448601422009808, -0.25769804707937372]
    q32: [-0.25769804707937372, -1.0650703203020357, 0.86409137585663121, -1.4973787772961091, -1.499999999944533, -1.2453263035769553]
    q41: [1.0873699146813696, 1.2961214947604618, 0, 0, 0, 0.31151390952861435]
    q42: [0.31151390952861435, 0.70270991994872256, 1.8, 1.8, 1.8, 1.0873699146813696]
properties:
  dtheta_plus: 0
  step_length: 0.39999999999999991
  step_height: 0.20000000000000001
  step_duration: 599700.25392120355
  speed: 6.6699988433314413e-07
  max_abs_torque: 163.22696524066853
  min_normal_force_mg: 0.16197452548693161
  max_friction_ratio: 3.2793167931241256
  swing_clearance_mid: 0.20335478618073793
  cost_of_transport: 1.8269201807531033
  torque_cost: 11497647186.270411
  zero_dynamics_eigenvalue: 0.44350927000846446
  impact_friction_ratio: 0.065354221860455614
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.10385e+10
  max_constraint_violation: 225.441
  feasible: false
  evaluations: 683
  seconds: 0.217283
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.2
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
  constraint.periodicity: -1.22183
  constraint.eigenvalue: -0.456491
  constraint.phase_velocity: 225.441
  constraint.torque_q31: 0.167165
  constraint.torque_q32: -0.531997
  constraint.torque_q41: -0.685897
  constraint.torque_q42: -0.980718
  constraint.normal_force: 0.0361935
  constraint.friction+: -0.332345
  constraint.friction-: 0.53017
  constraint.torso: -0.290504
  constraint.contact_pull: -0.163806
  constraint.reach: 1.46787e-05
  constraint.clearance: 0.224652
  constraint.corner_current_back: -4.60719
  constraint.corner_target_near: -3.11853
  constraint.clearance_mid: -3.0671
  constraint.swing_descent: -24.0616
  constraint.touchdown_forward: -6.78629
  constraint.impact_friction+: -0.433721
  constraint.impact_friction-: -0.564151
  constraint.liftoff: -0.225035
  constraint.speed_min: 0.999997
