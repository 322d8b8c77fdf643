format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34260354572751456
  theta_minus: 0.49688660988162436
bezier:
  degree: 5
  coefficients:
    q31: [-0.34717515352625877, -0.78468884978461251, 0.092319873439178649, 0.28606628138007389, 0.51925953165268834, 0.51184696623275616]
    q32: [0.51184696623275616, 0.073010249543513206, -0.042204406927659727, -1.288245967913604, -0.30880639837116275, -0.34717515352625877]
    q41: [0.053309930525925843, 0.32890754958631918, 5.9537259853517649e-19, 0, 8.3122589129518561e-16, 0.014246002226173773]
    q42: [0.014246002226173773, 0.20980536665456348, 1.0629917745130077, 1.799999999999996, 5.1375119240207362e-17, 0.053309930525925843]
properties:
  dtheta_plus: 0.78700724639333619
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.3361681796601204
  speed: 0.48646570835517106
  max_abs_torque: 43.568257611767983
  min_normal_force_mg: 0.93610062324013432
  max_friction_ratio: 0.41297937049779043
  swing_clearance_mid: 0.082274680479170803
  cost_of_transport: 0.16004631591600377
  torque_cost: 1135.9748128617734
  zero_dynamics_eigenvalue: 0.53871030764963457
  impact_friction_ratio: 0.30468786281790544
  liftoff_velocity: 0.42697946351616611
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1135.97
  max_constraint_violation: 2.65512e-06
  feasible: true
  evaluations: 786
  seconds: 0.186694
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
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
  constraint.periodicity: -2.34378e-06
  constraint.eigenvalue: -0.36129
  constraint.phase_velocity: -1.22103
  constraint.torque_q31: -0.915635
  constraint.torque_q32: -0.970846
  constraint.torque_q41: -0.975207
  constraint.torque_q42: -0.995296
  constraint.normal_force: -0.736191
  constraint.friction+: -0.0832727
  constraint.friction-: -0.349064
  constraint.torso: -0.751602
  constraint.contact_pull: 2.65512e-06
  constraint.reach: -0.4
  constraint.clearance: -0.147185
  constraint.corner_previous_front: -0.0443191
  constraint.corner_current_front: -1.23373
  constraint.clearance_mid: -0.645494
  constraint.swing_descent: -5.28744
  constraint.touchdown_forward: -8.08064e-08
  constraint.impact_friction+: -0.769751
  constraint.impact_friction-: -0.186832
  constraint.liftoff: -0.292377
  constraint.speed_min: -0.621599
