format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26013688392711543
  theta_minus: 0.44269161324617057
bezier:
  degree: 5
  coefficients:
    q31: [-0.21455296976718821, -0.31320546980895569, -0.1311546261534933, 0.7824350902335766, 0.045625472695360582, 0.015931937857572714]
    q32: [0.015931937857572714, -0.20859167902791226, -0.75365991505006202, -0.10900229404479948, -0.4052843451187369, -0.21455296976718821]
    q41: [0.12722165889702539, -0.067054250782678876, 0, 0.28842969201540442, 0.92572634041981283, 1.0719088379940755]
    q42: [1.0719088379940755, 1.0869888056170562, 1.7171239100219788, 0.88806612866292733, 0.50332864500961993, 0.12722165889702539]
properties:
  dtheta_plus: 0.64548801042271886
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 1.4805655009339662
  speed: 0.3377088009173464
  max_abs_torque: 70.43461145044283
  min_normal_force_mg: 0.9003696765485989
  max_friction_ratio: 0.49999668336866671
  swing_clearance_mid: 0.10794891577955179
  cost_of_transport: 0.38364875368230877
  torque_cost: 3206.7005073493797
  zero_dynamics_eigenvalue: 0.47873884311505743
  impact_friction_ratio: 0.19363234543570557
  liftoff_velocity: 0.32877142856535424
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3206.67
  max_constraint_violation: 9.58879e-06
  feasible: true
  evaluations: 1921
  seconds: 0.470416
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -9.58879e-06
  constraint.eigenvalue: -0.421261
  constraint.phase_velocity: -0.0165538
  constraint.torque_q31: -0.915435
  constraint.torque_q32: -0.989694
  constraint.torque_q41: -0.780866
  constraint.torque_q42: -0.998206
  constraint.normal_force: -0.700956
  constraint.friction+: -1.93535e-06
  constraint.friction-: -0.418184
  constraint.torso: -0.496617
  constraint.contact_pull: 6.38383e-06
  constraint.reach: -0.4
  constraint.clearance: -7.78695e-07
  constraint.corner_previous_front: -1.81566e-06
  constraint.corner_current_front: -2.04036
  constraint.clearance_mid: -1.15898
  constraint.swing_descent: -5.98207
  constraint.touchdown_forward: -4.18651e-06
  constraint.impact_friction+: -0.680984
  constraint.impact_friction-: -0.300781
  constraint.liftoff: -0.206174
  constraint.speed_min: -0.125883
