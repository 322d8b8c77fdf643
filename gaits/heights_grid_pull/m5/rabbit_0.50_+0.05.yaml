format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36014478748995349
  theta_minus: 0.29227085603763847
bezier:
  degree: 5
  coefficients:
    q31: [-0.98042218618049382, -1.150164314347546, -0.72133300864794658, 0.73117933400586044, -0.07534410727570226, -0.055024428638086764]
    q32: [-0.055024428638086764, -0.27524927386235337, -0.6658702588781612, -1.1607689053557877, -1.5, -0.98042218618049382]
    q41: [0.59445795576874783, 0.67515957602424836, 4.1822251770681079e-21, 1.0058516248644817e-20, 0, 0.048493727739117913]
    q42: [0.048493727739117913, 0.19130930810841193, 1.8, 1.8, 1.4302301487481202, 0.59445795576874783]
properties:
  dtheta_plus: 0.78104448873807653
  step_length: 0.50000000000000011
  step_height: 0.050000000000000003
  step_duration: 1.2550702606119581
  speed: 0.3983840711484995
  max_abs_torque: 50.260110588040256
  min_normal_force_mg: 0.69728934478956295
  max_friction_ratio: 0.49999998860533024
  swing_clearance_mid: 0.18669747100187795
  cost_of_transport: 0.27908305372726189
  torque_cost: 1653.2454489960221
  zero_dynamics_eigenvalue: 0.49838302394013811
  impact_friction_ratio: 0.083022244752741725
  liftoff_velocity: 0.31870674369070451
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1653.24
  max_constraint_violation: 2.57678e-06
  feasible: true
  evaluations: 2720
  seconds: 0.660344
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -2.57678e-06
  constraint.eigenvalue: -0.401617
  constraint.phase_velocity: -2.09158
  constraint.torque_q31: -0.887728
  constraint.torque_q32: -0.95942
  constraint.torque_q41: -0.942201
  constraint.torque_q42: -0.994047
  constraint.normal_force: -0.497289
  constraint.friction+: 6.11896e-07
  constraint.friction-: -0.301562
  constraint.torso: -0.263101
  constraint.contact_pull: 2.53732e-06
  constraint.reach: -0.388811
  constraint.clearance: 1.4989e-10
  constraint.corner_current_back: -3.17144
  constraint.corner_target_near: -2.12908
  constraint.clearance_mid: -2.73395
  constraint.swing_descent: -12.2369
  constraint.touchdown_forward: 7.13274e-09
  constraint.impact_friction+: -0.581023
  constraint.impact_friction-: -0.415548
  constraint.liftoff: -0.270809
  constraint.speed_min: -0.327981
