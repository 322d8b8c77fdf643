format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.078625610655719796
  theta_minus: 0.44876750630685536
bezier:
  degree: 5
  coefficients:
    q31: [-0.00015201050836180507, 0.16090108453514215, -0.071052134950188597, 0.33672931493484126, 0.079003538856230987, -0.018367088392156145]
    q32: [-0.018367088392156145, -0.22949121250406004, -0.8838828791397918, -0.25506260032025513, -0.22032990466608998, -0.00015201050836180507]
    q41: [0.10076960500333343, -0.18135256099687402, 5.1915575779502127e-18, 0.28308174340412401, 0.85144257689806346, 1.1919859946960725]
    q42: [1.1919859946960725, 1.636744706490153, 1.8, 1.8, 1.0340132588226403, 0.10076960500333343]
properties:
  dtheta_plus: 0.49415904966929697
  step_length: 0.35000000000000003
  step_height: -0.20000000000000001
  step_duration: 0.72673835872674353
  speed: 0.48160386168855224
  max_abs_torque: 27.048556465766374
  min_normal_force_mg: 0.19916304081737304
  max_friction_ratio: 0.28832567926443237
  swing_clearance_mid: 0.24598299018677053
  cost_of_transport: 0.43655832773906594
  torque_cost: 396.58039050221049
  zero_dynamics_eigenvalue: 0.20851902709560127
  impact_friction_ratio: 0.12642045062894769
  liftoff_velocity: 0.60926647008845536
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 396.579
  max_constraint_violation: 8.98701e-06
  feasible: true
  evaluations: 1927
  seconds: 0.353043
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: -3.61923e-06
  constraint.eigenvalue: -0.691481
  constraint.phase_velocity: -2.67831
  constraint.torque_q31: -0.991466
  constraint.torque_q32: -0.987846
  constraint.torque_q41: -0.986693
  constraint.torque_q42: -0.967483
  constraint.normal_force: 8.98701e-06
  constraint.friction+: -0.111774
  constraint.friction-: -0.0423333
  constraint.torso: -0.751783
  constraint.reach: -0.4
  constraint.clearance: -1.12337e-06
  constraint.corner_previous_front: -0.179789
  constraint.corner_current_front: -3.35425
  constraint.clearance_mid: -3.91966
  constraint.swing_descent: -8.90827
  constraint.impact_friction+: -0.621474
  constraint.impact_friction-: -0.37063
  constraint.liftoff: -0.311007
  constraint.speed_min: -0.60535
