format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1357768437936876
  theta_minus: 0.45768831265681553
bezier:
  degree: 5
  coefficients:
    q31: [0.23554528046332487, -0.12859745412670057, 0.40811332096508102, 0.15251391923903418, 0.66192876714856919, 0.25768831265681569]
    q32: [0.25768831265681569, -0.59945367735299493, -0.51749711611114146, -0.82073778498555727, 0.32795195631058055, 0.23554528046332487]
    q41: [0.057355751485975118, -0.42230449492669875, 0.43240149305203701, 0.67166013213578846, 0.77524300704021143, 1.2]
    q42: [1.2, 1.6686664893701861, 1.119410931582127, 1.7952162547668065, 0.42176664012861648, 0.057355751485975118]
properties:
  dtheta_plus: 0.30282158441253587
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 1.3266677788347605
  speed: 0.30150728492956108
  max_abs_torque: 126.95014961243976
  min_normal_force_mg: 1.0678641783442382
  max_friction_ratio: 0.11313066497983773
  swing_clearance_mid: 0.13446543713561676
  cost_of_transport: 0.84379193111665196
  torque_cost: 8385.0504599496071
  zero_dynamics_eigenvalue: 0.45156585365711621
  impact_friction_ratio: 0.10663170686791854
  liftoff_velocity: 0.3632785458799091
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8385.04
  max_constraint_violation: 5.85893e-06
  feasible: true
  evaluations: 5204
  seconds: 0.88517
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.34257e-06
  constraint.eigenvalue: -0.448434
  constraint.phase_velocity: -0.000140625
  constraint.torque_q31: -0.653149
  constraint.torque_q32: -0.990738
  constraint.torque_q41: -0.284633
  constraint.torque_q42: -0.997778
  constraint.normal_force: -0.868254
  constraint.friction+: -0.464946
  constraint.friction-: -0.514566
  constraint.torso: -0.157953
  constraint.contact_pull: 5.85893e-06
  constraint.reach: -0.4
  constraint.clearance: -2.45515e-09
  constraint.corner_previous_front: 4.19828e-06
  constraint.corner_current_front: -3.22364
  constraint.clearance_mid: -1.68931
  constraint.swing_descent: -9.84492
  constraint.touchdown_forward: 2.74083e-09
  constraint.impact_friction+: -0.603212
  constraint.impact_friction-: -0.391151
  constraint.liftoff: -0.33831
  constraint.speed_min: -0.00504962
