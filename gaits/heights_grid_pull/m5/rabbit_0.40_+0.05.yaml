format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29591884316116879
  theta_minus: 0.22430217497536786
bezier:
  degree: 5
  coefficients:
    q31: [-0.81720673159449209, -0.78755425371407262, -0.58821169811669383, 0.65265590245640959, -0.059380866815744546, -0.036521611644533519]
    q32: [-0.036521611644533519, -0.20281063217520695, -0.76281038503907872, -1.3746835642053403, -1.5, -0.81720673159449209]
    q41: [0.61742465837418781, 0.46204767691972221, 1.0709818038809723e-14, 2.408709971771342e-14, 1.0525786211631252e-14, 0.096496454747343877]
    q42: [0.096496454747343877, 0.27913478931167085, 1.8, 1.7999999999999592, 1.7204214150744206, 0.61742465837418781]
properties:
  dtheta_plus: 0.70935241867202836
  step_length: 0.39999999999999997
  step_height: 0.050000000000000003
  step_duration: 1.2040529050428797
  speed: 0.33221131590206565
  max_abs_torque: 40.852667726626848
  min_normal_force_mg: 0.62648674505120194
  max_friction_ratio: 0.49434533318590962
  swing_clearance_mid: 0.21149503487705351
  cost_of_transport: 0.35995333882107605
  torque_cost: 1505.5733497980166
  zero_dynamics_eigenvalue: 0.53879186082586294
  impact_friction_ratio: 0.021654408368817012
  liftoff_velocity: 0.39767140370943621
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1505.57
  max_constraint_violation: 2.28686e-06
  feasible: true
  evaluations: 1040
  seconds: 0.278504
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.28686e-06
  constraint.eigenvalue: -0.361208
  constraint.phase_velocity: -1.49543
  constraint.torque_q31: -0.925935
  constraint.torque_q32: -0.926355
  constraint.torque_q41: -0.95197
  constraint.torque_q42: -0.971402
  constraint.normal_force: -0.426486
  constraint.friction+: -0.00354172
  constraint.friction-: -0.32532
  constraint.torso: -0.513017
  constraint.contact_pull: -0.00572631
  constraint.reach: -0.140993
  constraint.clearance: 1.92907e-10
  constraint.corner_current_back: -3.0017
  constraint.corner_target_near: -3.60195
  constraint.clearance_mid: -3.2299
  constraint.swing_descent: -16.7842
  constraint.touchdown_forward: -1.53994e-08
  constraint.impact_friction+: -0.521532
  constraint.impact_friction-: -0.478233
  constraint.liftoff: -0.390314
  constraint.speed_min: -0.107395
