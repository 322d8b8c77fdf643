format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37348503891903961
  theta_minus: 0.3079937091750371
bezier:
  degree: 5
  coefficients:
    q31: [-1.161713881860571, -1.7485646073846632, -0.94834003064091343, 0.85627792850046069, 0.25329091512235574, -0.084306557047257036]
    q32: [-0.084306557047257036, -0.67845605262044195, 0.53064400780154219, -1.5, -1.5, -1.161713881860571]
    q41: [0.96725656430129259, 1.2205562147028504, 0, 0, 0, 0.17539941086281807]
    q42: [0.17539941086281807, 0.43605562109137319, 1.8, 1.6939603783276296, 1.8, 0.96725656430129259]
properties:
  dtheta_plus: 0.61193425169808524
  step_length: 0.50000000000000011
  step_height: 0.10000000000000001
  step_duration: 1.3855406261947185
  speed: 0.3608699669624354
  max_abs_torque: 99.778252422698529
  min_normal_force_mg: 0.8026641974103873
  max_friction_ratio: 0.40690961869315528
  swing_clearance_mid: 0.216054469744558
  cost_of_transport: 0.54188870175302672
  torque_cost: 4750.6158503783909
  zero_dynamics_eigenvalue: 0.45465653886110369
  impact_friction_ratio: 0.097992905609378345
  liftoff_velocity: 0.14416737413478897
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4750.6
  max_constraint_violation: 9.63878e-06
  feasible: true
  evaluations: 5013
  seconds: 1.24622
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -9.63878e-06
  constraint.eigenvalue: -0.445343
  constraint.phase_velocity: -1.66132
  constraint.torque_q31: -0.859383
  constraint.torque_q32: -0.812052
  constraint.torque_q41: -0.557517
  constraint.torque_q42: -0.972913
  constraint.normal_force: -0.602663
  constraint.friction+: -0.180039
  constraint.friction-: -0.143596
  constraint.torso: 7.35183e-06
  constraint.contact_pull: -0.346294
  constraint.reach: -5.92913e-07
  constraint.clearance: -6.54175e-07
  constraint.corner_current_back: -4.05511
  constraint.corner_target_near: -3.39163
  constraint.clearance_mid: -3.32109
  constraint.swing_descent: -18.2679
  constraint.touchdown_forward: -3.30293
  constraint.impact_friction+: -0.400091
  constraint.impact_friction-: -0.595142
  constraint.liftoff: -0.174256
  constraint.speed_min: -0.20315
