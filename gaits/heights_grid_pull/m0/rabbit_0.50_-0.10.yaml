format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26831329825112432
  theta_minus: 0.40522809242620161
bezier:
  degree: 5
  coefficients:
    q31: [-0.15536343177957096, -0.2615301736910548, -0.3004473911497586, 0.95960066574037661, 0.13317378631261839, 0.11558573985801279]
    q32: [0.11558573985801279, 0.0010238325398448239, -0.95520722450135687, 0.207785852808578, -0.17394981096098738, -0.15536343177957096]
    q41: [0.035188914316719257, 0.093320492658008625, 0, 0.042582347869974425, 0.72211996660500166, 0.8403733523962037]
    q42: [0.8403733523962037, 0.86175553128801163, 1.7999999999999627, 0.64258781417954236, 0, 0.035188914316719257]
properties:
  dtheta_plus: 0.7867926925121812
  step_length: 0.49999999999999994
  step_height: -0.10000000000000001
  step_duration: 1.4080172179765458
  speed: 0.35510929384695122
  max_abs_torque: 49.41322978564812
  min_normal_force_mg: 0.81090633241350152
  max_friction_ratio: 0.50000638574286671
  swing_clearance_mid: 0.079414571090700492
  cost_of_transport: 0.24211117852411682
  torque_cost: 1699.3022257391062
  zero_dynamics_eigenvalue: 0.55338651212321843
  impact_friction_ratio: 0.21877071509552598
  liftoff_velocity: 0.36479796655458147
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1699.3
  max_constraint_violation: 5.66993e-06
  feasible: true
  evaluations: 596
  seconds: 0.165437
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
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
  constraint.periodicity: 4.8565e-07
  constraint.eigenvalue: -0.346613
  constraint.phase_velocity: -0.193112
  constraint.torque_q31: -0.950105
  constraint.torque_q32: -0.97919
  constraint.torque_q41: -0.891481
  constraint.torque_q42: -0.989206
  constraint.normal_force: -0.611403
  constraint.friction+: 5.66993e-06
  constraint.friction-: -0.353882
  constraint.torso: -0.465281
  constraint.contact_pull: 3.18928e-07
  constraint.reach: -0.379766
  constraint.clearance: 3.18295e-06
  constraint.corner_previous_front: 1.25244e-07
  constraint.corner_current_front: -1.3329
  constraint.clearance_mid: -0.588291
  constraint.swing_descent: -5.21433
  constraint.touchdown_forward: -1.26281
  constraint.impact_friction+: -0.702164
  constraint.impact_friction-: -0.274732
  constraint.liftoff: -0.254378
  constraint.speed_min: -0.183686
