format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27249977965926409
  theta_minus: 0.53235121277406494
bezier:
  degree: 5
  coefficients:
    q31: [-0.10374759160613825, -1.2852244615392712, 1.0063200541115644, 0.58018669312454885, 0.44824384794984246, 0.16512930861212669]
    q32: [0.16512930861212669, -1.1492286102806759, -0.08742776299090313, -0.25181233600166292, -0.023075724106961498, -0.10374759160613825]
    q41: [0.12802671353950237, 0.0058579100790050326, 0.0089499031882883801, 0.70484496261528951, 0.99133266803751907, 1.1999748979696305]
    q42: [1.1999748979696305, 1.331045930835604, 1.7999992469174857, 0.94561498294964386, 0.46420013373480273, 0.12802671353950237]
properties:
  dtheta_plus: 0.39308061999143734
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 1.4882567484371958
  speed: 0.3695598898359102
  max_abs_torque: 73.310807316879163
  min_normal_force_mg: 0.78088232926816858
  max_friction_ratio: 0.24256856334206681
  swing_clearance_mid: 0.11797207896222861
  cost_of_transport: 0.48308175109819851
  torque_cost: 3982.0542311879794
  zero_dynamics_eigenvalue: 0.47624066481590899
  impact_friction_ratio: 0.20266711025067502
  liftoff_velocity: 0.28070720407061078
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3982.04
  max_constraint_violation: 3.63883e-06
  feasible: true
  evaluations: 1785
  seconds: 0.456374
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -2.5211e-06
  constraint.eigenvalue: -0.423759
  constraint.phase_velocity: -0.972857
  constraint.torque_q31: -0.895626
  constraint.torque_q32: -0.995348
  constraint.torque_q41: -0.76181
  constraint.torque_q42: -0.998072
  constraint.normal_force: -0.580882
  constraint.friction+: -0.201024
  constraint.friction-: -0.345308
  constraint.torso: -0.0550946
  constraint.contact_pull: 3.63883e-06
  constraint.reach: -0.399195
  constraint.clearance: 2.7952e-10
  constraint.corner_previous_front: 8.18494e-09
  constraint.corner_current_front: -2.7811
  constraint.clearance_mid: -1.35944
  constraint.swing_descent: -6.60303
  constraint.touchdown_forward: -3.98452e-10
  constraint.impact_friction+: -0.688666
  constraint.impact_friction-: -0.291408
  constraint.liftoff: -0.181192
  constraint.speed_min: -0.231977
