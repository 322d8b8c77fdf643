format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16358336487344272
  theta_minus: 0.35118528817738992
bezier:
  degree: 5
  coefficients:
    q31: [-0.18128858017478638, 0.043584899877054745, 0.097326569213455352, 0.070324447807947041, 0.21208149096016887, 0.21406660208837749]
    q32: [0.21406660208837749, 0.099748624575230316, -0.31622986091583932, -0.86296653588262484, -0.49354623928772418, -0.18128858017478638]
    q41: [0.1481430607752664, -0.060997265426636749, 0, 0, 0.096821249315806754, 0.38697000235060391]
    q42: [0.38697000235060391, 0.81531786352819591, 1.7999999999999998, 1.8, 0.98471741390211487, 0.1481430607752664]
properties:
  dtheta_plus: 0.98409688591862277
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.60864463380625622
  speed: 0.65719794077298643
  max_abs_torque: 10.938185542097855
  min_normal_force_mg: 0.20000036618195211
  max_friction_ratio: 0.50004143924478173
  swing_clearance_mid: 0.21275835619684769
  cost_of_transport: 0.13275377515456285
  torque_cost: 61.711422362699309
  zero_dynamics_eigenvalue: 0.48406850413448199
  impact_friction_ratio: 0.27323385179083626
  liftoff_velocity: 0.69492921766649396
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 61.7114
  max_constraint_violation: 8.23222e-06
  feasible: true
  evaluations: 816
  seconds: 0.131355
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 4.16294e-07
  constraint.eigenvalue: -0.415931
  constraint.phase_velocity: -8.72272
  constraint.torque_q31: -0.998477
  constraint.torque_q32: -0.994682
  constraint.torque_q41: -0.999155
  constraint.torque_q42: -0.995696
  constraint.normal_force: -6.8207e-07
  constraint.friction+: 8.23222e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.898846
  constraint.reach: -0.4
  constraint.clearance: 7.16341e-07
  constraint.corner_previous_front: -0.501028
  constraint.corner_current_front: -3.01566
  constraint.clearance_mid: -3.25517
  constraint.swing_descent: -4.21454
  constraint.impact_friction+: -0.745892
  constraint.impact_friction-: -0.218748
  constraint.liftoff: -0.42549
  constraint.speed_min: -1.19066
