format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17224862207867792
  theta_minus: 0.23443436516665084
bezier:
  degree: 5
  coefficients:
    q31: [-0.21960388316009527, -0.11830424974647273, -0.18593574498242854, 0.23752431679131428, -0.19237733430931536, -0.21316574284253587]
    q32: [-0.21316574284253587, -0.28082830699599692, -1.084479277449546, -0.84420370260811195, -0.5156643497228045, -0.21960388316009527]
    q41: [0.19013735275271046, 0.02034644476304534, 0, 0.25727152446847157, 0.79425068868182525, 0.99062704660824907]
    q42: [0.99062704660824907, 1.1385814443697777, 1.6488598208067569, 1.8, 0.66246393145388194, 0.19013735275271046]
properties:
  dtheta_plus: 0.52853158567297498
  step_length: 0.29999999999999999
  step_height: -0.10000000000000001
  step_duration: 0.99999265387675718
  speed: 0.30000220385316262
  max_abs_torque: 63.946427199757501
  min_normal_force_mg: 1.019381920614449
  max_friction_ratio: 0.32073879427339258
  swing_clearance_mid: 0.18312546021326337
  cost_of_transport: 0.5610164820270318
  torque_cost: 3152.2289004346853
  zero_dynamics_eigenvalue: 0.51716376420869503
  impact_friction_ratio: 0.086044799017327561
  liftoff_velocity: 0.36690101292041583
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3152.23
  max_constraint_violation: 3.06401e-06
  feasible: true
  evaluations: 2567
  seconds: 0.616795
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 1.69911e-06
  constraint.eigenvalue: -0.382836
  constraint.phase_velocity: -0.687622
  constraint.torque_q31: -0.946012
  constraint.torque_q32: -0.959938
  constraint.torque_q41: -0.820433
  constraint.torque_q42: -0.997358
  constraint.normal_force: -0.81952
  constraint.friction+: -0.19709
  constraint.friction-: -0.543932
  constraint.torso: -0.842592
  constraint.contact_pull: 3.06401e-06
  constraint.reach: -0.4
  constraint.clearance: -1.90614e-07
  constraint.corner_previous_front: -2.62998e-08
  constraint.corner_current_front: -3.38028
  constraint.clearance_mid: -2.66251
  constraint.swing_descent: -8.3433
  constraint.touchdown_forward: 2.69794e-06
  constraint.impact_friction+: -0.583887
  constraint.impact_friction-: -0.412431
  constraint.liftoff: -0.338514
  constraint.speed_min: -9.87767e-07
