format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26999033168129916
  theta_minus: 0.18505643892413715
bezier:
  degree: 5
  coefficients:
    q31: [-0.78393624833186748, -0.74738547257282861, -0.46690439934070849, 0.44507012728537299, -0.087514317201437639, -0.092101629269144766]
    q32: [-0.092101629269144766, -0.29496753484176341, -0.62144964353018295, -1.5, -1.5, -0.78393624833186748]
    q41: [0.62036956726207149, 0.4345535879407757, 3.3045529305292514e-16, 8.8358877167542781e-17, 0, 0.14679387034749866]
    q42: [0.14679387034749866, 0.39184068661428706, 1.8, 1.680682687276869, 1.8, 0.62036956726207149]
properties:
  dtheta_plus: 0.59665465264182482
  step_length: 0.34999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.16666728864469
  speed: 0.29999984006287922
  max_abs_torque: 43.86235056900383
  min_normal_force_mg: 0.77463802789305403
  max_friction_ratio: 0.33529649547951057
  swing_clearance_mid: 0.2091026243422584
  cost_of_transport: 0.44756194660454329
  torque_cost: 1972.0831082944412
  zero_dynamics_eigenvalue: 0.58049314993718704
  impact_friction_ratio: 0.00012285795978434855
  liftoff_velocity: 0.37541005166906605
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1972.08
  max_constraint_violation: 3.40764e-07
  feasible: true
  evaluations: 1224
  seconds: 0.296869
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -2.27616e-08
  constraint.eigenvalue: -0.319507
  constraint.phase_velocity: -1.03856
  constraint.torque_q31: -0.914771
  constraint.torque_q32: -0.932998
  constraint.torque_q41: -0.932435
  constraint.torque_q42: -0.962813
  constraint.normal_force: -0.574638
  constraint.friction+: -0.127586
  constraint.friction-: -0.403023
  constraint.torso: -0.549482
  constraint.contact_pull: -0.139177
  constraint.reach: -3.76117e-06
  constraint.clearance: -1.30788e-08
  constraint.corner_current_back: -3.04305
  constraint.corner_target_near: -3.82546
  constraint.clearance_mid: -3.18205
  constraint.swing_descent: -19.4995
  constraint.touchdown_forward: 3.23288e-08
  constraint.impact_friction+: -0.499877
  constraint.impact_friction-: -0.500123
  constraint.liftoff: -0.424758
  constraint.speed_min: 3.40764e-07
