format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28014980789067706
  theta_minus: 0.48845287171152668
bezier:
  degree: 5
  coefficients:
    q31: [-0.18145469221766691, -0.45132413891070533, -0.13388285425310711, 0.78850257497875953, 0.14181024605686107, 0.094529680317650813]
    q32: [0.094529680317650813, -0.22147571279661044, -0.78747846536460486, -0.013671583298289084, -0.17352939371557105, -0.18145469221766691]
    q41: [0.021832434049055695, 0.0077524039075455506, 0, 0.27164325388494565, 0.86675148389081358, 1.0070690481828277]
    q42: [1.0070690481828277, 1.0265717353428856, 1.8, 0.79082366977994911, 1.0091603473146938e-20, 0.021832434049055695]
properties:
  dtheta_plus: 0.66063338135186511
  step_length: 0.54999999999999993
  step_height: -0.14999999999999999
  step_duration: 1.5386793369366654
  speed: 0.35744939624326605
  max_abs_torque: 69.29454413277611
  min_normal_force_mg: 0.91649477069173335
  max_friction_ratio: 0.5000000044226397
  swing_clearance_mid: 0.087662613522544008
  cost_of_transport: 0.331468349024297
  torque_cost: 2952.2870211334853
  zero_dynamics_eigenvalue: 0.49170613448855566
  impact_friction_ratio: 0.24138852951452389
  liftoff_velocity: 0.33642032865271698
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2952.28
  max_constraint_violation: 2.12741e-06
  feasible: true
  evaluations: 1615
  seconds: 0.398537
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -1.52228e-06
  constraint.eigenvalue: -0.408294
  constraint.phase_velocity: -0.000209014
  constraint.torque_q31: -0.909177
  constraint.torque_q32: -0.994477
  constraint.torque_q41: -0.787444
  constraint.torque_q42: -0.991243
  constraint.normal_force: -0.716719
  constraint.friction+: 1.63474e-07
  constraint.friction-: -0.396081
  constraint.torso: -0.493446
  constraint.contact_pull: 2.12741e-06
  constraint.reach: -0.36017
  constraint.clearance: 3.46046e-09
  constraint.corner_previous_front: 6.367e-08
  constraint.corner_current_front: -1.64765
  constraint.clearance_mid: -0.753252
  constraint.swing_descent: -5.76367
  constraint.touchdown_forward: -1.33389
  constraint.impact_friction+: -0.720689
  constraint.impact_friction-: -0.251391
  constraint.liftoff: -0.206293
  constraint.speed_min: -0.191537
