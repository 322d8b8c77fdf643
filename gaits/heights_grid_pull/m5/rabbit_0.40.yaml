format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24962940288261509
  theta_minus: 0.2567285546953047
bezier:
  degree: 5
  coefficients:
    q31: [-0.40803569891321601, -0.31980685914868501, -0.18521082129213493, 0.23154243802895597, 0.043624509936656342, 0.12873447194451859]
    q32: [0.12873447194451859, 0.13814746901149821, -0.40283919539867324, -0.64517468980192272, -0.62102152636430563, -0.40803569891321601]
    q41: [0.15104850754181132, 0.15718545021505673, 1.3685931668887806e-15, 2.0588406332436651e-17, 4.6066268001251388e-16, 0.090224080982181737]
    q42: [0.090224080982181737, 0.2313378515932307, 1.8, 0.99376782565153521, 0.31449233774383267, 0.15104850754181132]
properties:
  dtheta_plus: 0.86902845245371507
  step_length: 0.40000000000000002
  step_duration: 1.1123374860569162
  speed: 0.35960309259912221
  max_abs_torque: 35.424607249716111
  min_normal_force_mg: 0.74854719870014286
  max_friction_ratio: 0.46926328961212804
  swing_clearance_mid: 0.094657993088315906
  cost_of_transport: 0.10732504917997396
  torque_cost: 386.34279915553748
  zero_dynamics_eigenvalue: 0.70048476824327022
  impact_friction_ratio: 0.17287891490105753
  liftoff_velocity: 0.34747371246393105
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 386.342
  max_constraint_violation: 3.37945e-06
  feasible: true
  evaluations: 543
  seconds: 0.139639
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.39593e-06
  constraint.eigenvalue: -0.199515
  constraint.phase_velocity: -0.71271
  constraint.torque_q31: -0.944226
  constraint.torque_q32: -0.988569
  constraint.torque_q41: -0.985472
  constraint.torque_q42: -0.992566
  constraint.normal_force: -0.548546
  constraint.friction+: -0.0230071
  constraint.friction-: -0.297225
  constraint.torso: -0.852607
  constraint.contact_pull: 3.37945e-06
  constraint.reach: -0.4
  constraint.clearance: 1.45873e-10
  constraint.clearance_mid: -0.89316
  constraint.swing_descent: -3.64771
  constraint.touchdown_forward: -2.82261e-10
  constraint.impact_friction+: -0.663044
  constraint.impact_friction-: -0.32234
  constraint.liftoff: -0.307178
  constraint.speed_min: -0.198694
