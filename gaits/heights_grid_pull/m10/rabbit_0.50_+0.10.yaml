format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37580700340535356
  theta_minus: 0.3040485453999211
bezier:
  degree: 5
  coefficients:
    q31: [-1.1567657042514132, -1.7544940466167909, -0.88107252490980326, 0.65505105485190807, 0.24995719869229621, -0.068548069299142422]
    q32: [-0.068548069299142422, -0.64644387009168214, 0.83196579471888421, -1.5, -1.5, -1.1567657042514132]
    q41: [0.95119370778171675, 1.2075977047988244, 0, 0, 1.1621556734125018e-19, 0.13446953548772453]
    q42: [0.13446953548772453, 0.34544350444150707, 1.8, 1.321399878481448, 1.8, 0.95119370778171675]
properties:
  dtheta_plus: 0.58328330459616207
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.419399017204324
  speed: 0.35226176285848765
  max_abs_torque: 104.42441985538123
  min_normal_force_mg: 0.96702465326899689
  max_friction_ratio: 0.39083364149375743
  swing_clearance_mid: 0.19416737267466941
  cost_of_transport: 0.56915901206471065
  torque_cost: 5858.316051780248
  zero_dynamics_eigenvalue: 0.48128640760124736
  impact_friction_ratio: 0.087467166023831783
  liftoff_velocity: 0.12450500708082871
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5858.31
  max_constraint_violation: 3.51434e-06
  feasible: true
  evaluations: 4114
  seconds: 1.00285
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -3.51434e-06
  constraint.eigenvalue: -0.418714
  constraint.phase_velocity: -1.25051
  constraint.torque_q31: -0.830066
  constraint.torque_q32: -0.804069
  constraint.torque_q41: -0.515354
  constraint.torque_q42: -0.972107
  constraint.normal_force: -0.767024
  constraint.friction+: -0.238285
  constraint.friction-: -0.185647
  constraint.torso: 1.18772e-10
  constraint.contact_pull: -0.600969
  constraint.reach: -3.10862e-12
  constraint.clearance: -4.75439e-11
  constraint.corner_current_back: -3.39926
  constraint.corner_target_near: -3.03467
  constraint.clearance_mid: -2.88335
  constraint.swing_descent: -18.1543
  constraint.touchdown_forward: -3.15983
  constraint.impact_friction+: -0.410964
  constraint.impact_friction-: -0.585233
  constraint.liftoff: -0.158562
  constraint.speed_min: -0.174295
