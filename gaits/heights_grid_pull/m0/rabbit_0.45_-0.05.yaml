format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25370069864467992
  theta_minus: 0.33149953216234213
bezier:
  degree: 5
  coefficients:
    q31: [-0.235808190692923, -0.18447840218727363, -0.17930290593078477, 0.40988042047450557, 0.0024889302605875571, 0.079593247635410508]
    q32: [0.079593247635410508, 0.12221858431671734, -0.45110378563851156, -0.57057821561816868, -0.3495228440507413, -0.235808190692923]
    q41: [0.046623542618271938, 0.12154447385667055, 0, 0, 0.4932557186777195, 0.58622112757564915]
    q42: [0.58622112757564915, 0.63743967907223187, 1.276817109941389, 1.0550179968356517, 1.4002621194240191e-14, 0.046623542618271938]
properties:
  dtheta_plus: 0.92018384788782781
  step_length: 0.44999999999999996
  step_height: -0.050000000000000003
  step_duration: 1.2160163232846903
  speed: 0.37006082186829925
  max_abs_torque: 46.269934250917871
  min_normal_force_mg: 0.800499129938261
  max_friction_ratio: 0.49052959476751273
  swing_clearance_mid: 0.068922077649452629
  cost_of_transport: 0.14460759696342587
  torque_cost: 846.81533546046342
  zero_dynamics_eigenvalue: 0.58807443189491193
  impact_friction_ratio: 0.19043868848002737
  liftoff_velocity: 0.41248829473709059
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 846.816
  max_constraint_violation: 2.99591e-06
  feasible: true
  evaluations: 681
  seconds: 0.110367
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 4.25305e-07
  constraint.eigenvalue: -0.311926
  constraint.phase_velocity: -0.393704
  constraint.torque_q31: -0.904849
  constraint.torque_q32: -0.981585
  constraint.torque_q41: -0.947699
  constraint.torque_q42: -0.985818
  constraint.normal_force: -0.600712
  constraint.friction+: -0.00885255
  constraint.friction-: -0.285612
  constraint.torso: -0.841903
  constraint.contact_pull: 9.30538e-08
  constraint.reach: -0.363365
  constraint.clearance: 2.99591e-06
  constraint.corner_previous_front: -0.0544099
  constraint.corner_current_front: -0.980629
  constraint.clearance_mid: -0.378442
  constraint.swing_descent: -4.56256
  constraint.touchdown_forward: -1.69707
  constraint.impact_friction+: -0.678249
  constraint.impact_friction-: -0.304096
  constraint.liftoff: -0.301504
  constraint.speed_min: -0.23353
