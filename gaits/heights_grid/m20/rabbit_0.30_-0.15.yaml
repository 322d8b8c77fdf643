format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.076777346879204317
  theta_minus: 0.35363306298358976
bezier:
  degree: 5
  coefficients:
    q31: [-0.028246631984005066, 0.14991637278681641, -0.096388966461799369, 0.19180252847408674, 0.011551853426169423, -0.080416925058923061]
    q32: [-0.080416925058923061, -0.2478536134577754, -0.9330602504689971, -0.46951655791538593, -0.25711821210698693, -0.028246631984005066]
    q41: [0.09944955404252083, -0.13700043967954212, 1.7614889653683023e-16, 0.2275312628773544, 0.72536669609753601, 1.064610959917945]
    q42: [1.064610959917945, 1.4840568753366457, 1.7999999999999896, 1.7733222049800155, 0.89905184119859394, 0.09944955404252083]
properties:
  dtheta_plus: 0.54227759832883549
  step_length: 0.29999999999999999
  step_height: -0.14999999999999999
  step_duration: 0.6375282102398514
  speed: 0.47056741204774882
  max_abs_torque: 14.080487442371718
  min_normal_force_mg: 0.19995013646766241
  max_friction_ratio: 0.20198604598963094
  swing_clearance_mid: 0.22515505302170763
  cost_of_transport: 0.37628946468513219
  torque_cost: 272.22585939646444
  zero_dynamics_eigenvalue: 0.27109459196159136
  impact_friction_ratio: 0.11846963763514125
  liftoff_velocity: 0.66888572392783108
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height -0.15 m, degree 5, started from gaits/heights_grid/m15/rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 272.225
  max_constraint_violation: 7.17969e-06
  feasible: true
  evaluations: 535
  seconds: 0.0875212
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: -1.63432e-06
  constraint.eigenvalue: -0.628905
  constraint.phase_velocity: -2.79081
  constraint.torque_q31: -0.996239
  constraint.torque_q32: -0.99292
  constraint.torque_q41: -0.991456
  constraint.torque_q42: -0.991206
  constraint.normal_force: 7.17969e-06
  constraint.friction+: -0.0962311
  constraint.friction-: -0.0806706
  constraint.torso: -0.832172
  constraint.reach: -0.4
  constraint.clearance: -9.77451e-07
  constraint.corner_previous_front: -0.191831
  constraint.corner_current_front: -3.09313
  constraint.clearance_mid: -3.5031
  constraint.swing_descent: -9.57695
  constraint.impact_friction+: -0.614175
  constraint.impact_friction-: -0.378881
  constraint.liftoff: -0.414797
  constraint.speed_min: -0.56856
