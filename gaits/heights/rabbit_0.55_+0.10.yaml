format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43051191585023107
  theta_minus: 0.31545009025424547
bezier:
  degree: 5
  coefficients:
    q31: [-1.4247471096668374, -2.7128302066558643, -0.8817840294324335, 0.63606101756832023, 0.42865477866412061, -0.31313795728938781]
    q32: [-0.31313795728938781, -1.6462527928673483, -0.22837877641365986, -1.3333157091726322, -1.4503339574962675, -1.4247471096668374]
    q41: [0.87472441770274867, 1.080958934941634, 2.9552789771437302e-06, 0.012748448476099522, 9.6449259423683027e-22, 0.14343012515680262]
    q42: [0.14343012515680262, 0.40597326660928512, 1.8, 0.99157659182811775, 1.8, 0.87472441770274867]
properties:
  dtheta_plus: 0.49158318083624114
  step_length: 0.54999999999999993
  step_height: 0.10000000000000001
  step_duration: 1.3735606339745514
  speed: 0.40041916344713041
  max_abs_torque: 70.031894329753726
  min_normal_force_mg: 0.64610197584096474
  max_friction_ratio: 0.28092003382743697
  swing_clearance_mid: 0.14721993762367569
  cost_of_transport: 0.57127009806928231
  torque_cost: 3603.1945357274294
  zero_dynamics_eigenvalue: 0.40873259488774355
  impact_friction_ratio: 0.040615593371644741
  liftoff_velocity: 0.17555260703343706
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3603.19
  max_constraint_violation: 2.36083e-06
  feasible: true
  evaluations: 4872
  seconds: 0.768818
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.36083e-06
  constraint.eigenvalue: -0.491267
  constraint.phase_velocity: -4.42549
  constraint.torque_q31: -0.785901
  constraint.torque_q32: -0.978432
  constraint.torque_q41: -0.932778
  constraint.torque_q42: -0.996107
  constraint.normal_force: -0.446102
  constraint.friction+: -0.326186
  constraint.friction-: -0.340851
  constraint.clearance: -1.59595e-13
  constraint.corner_current_back: -2.46567
  constraint.corner_target_near: -3.71344
  constraint.clearance_mid: -1.9444
  constraint.swing_descent: -19.0344
  constraint.impact_friction+: -0.558924
  constraint.impact_friction-: -0.640088
  constraint.liftoff: -0.24093
