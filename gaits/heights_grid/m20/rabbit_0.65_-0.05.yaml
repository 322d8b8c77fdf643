format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34047195719152012
  theta_minus: 0.50010218095407122
bezier:
  degree: 5
  coefficients:
    q31: [-0.58221546762669119, -0.67584394791745706, 0.17647053199112514, -0.069158218296025573, 0.072452865870122257, 0.32281435250715451]
    q32: [0.32281435250715451, 0.058387707103464137, 0.98189054975802326, -1.0818062549420759, -1.02119524812389, -0.58221546762669119]
    q41: [0.1487799355952602, 0.18775295559889782, 1.2058509748828285e-16, 0, 5.9301220935787377e-19, 0.019868571618751499]
    q42: [0.019868571618751499, 0.32574000564806554, 0.12545270481988297, 1.8, 1.1591486955036494, 0.1487799355952602]
properties:
  dtheta_plus: 0.86042000926665363
  step_length: 0.65000000000000002
  step_height: -0.050000000000000003
  step_duration: 1.2417694888100104
  speed: 0.5234465863893113
  max_abs_torque: 42.490370291485576
  min_normal_force_mg: 0.59805951441532135
  max_friction_ratio: 0.49999967258748512
  swing_clearance_mid: 0.11381428737932209
  cost_of_transport: 0.15699817886370021
  torque_cost: 660.20894577632066
  zero_dynamics_eigenvalue: 0.41157420883828816
  impact_friction_ratio: 0.42369950369638609
  liftoff_velocity: 0.48581704654645369
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 660.204
  max_constraint_violation: 4.48394e-06
  feasible: true
  evaluations: 1125
  seconds: 0.180561
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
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
  constraint.periodicity: -4.48394e-06
  constraint.eigenvalue: -0.488426
  constraint.phase_velocity: -2.0125
  constraint.torque_q31: -0.919989
  constraint.torque_q32: -0.982489
  constraint.torque_q41: -0.997452
  constraint.torque_q42: -0.994014
  constraint.normal_force: -0.398058
  constraint.friction+: -2.63466e-07
  constraint.friction-: -0.447627
  constraint.torso: -0.63112
  constraint.reach: -0.4
  constraint.clearance: -5.52444e-07
  constraint.corner_previous_front: -0.691353
  constraint.corner_current_front: -1.51259
  constraint.clearance_mid: -1.27629
  constraint.swing_descent: -2.01429
  constraint.impact_friction+: -0.850507
  constraint.impact_friction-: -0.0702546
  constraint.liftoff: -0.230657
  constraint.speed_min: -0.744857
