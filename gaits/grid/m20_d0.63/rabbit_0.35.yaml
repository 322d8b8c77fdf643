format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20379316445495751
  theta_minus: 0.23933098019606491
bezier:
  degree: 5
  coefficients:
    q31: [-0.35043283408815246, -0.1118980715430975, 0.02805818543925994, -0.028779088421882693, 0.078250088228845383, 0.18627207905066406]
    q32: [0.18627207905066406, 0.2120465797805203, -0.017854363831288838, -0.97749107017893733, -0.7689607106744395, -0.35043283408815246]
    q41: [0.26414676832201534, 0.021597933134637592, 3.6943290074634218e-16, 1.2984331957827905e-16, 3.4787041339219443e-16, 0.07698523134642718]
    q42: [0.07698523134642718, 0.23310372055266215, 1.3423592056633964, 1.7999999999999998, 1.198593899353537, 0.26414676832201534]
properties:
  dtheta_plus: 0.89661780475196462
  step_length: 0.35000000000000003
  step_duration: 0.9399517272468334
  speed: 0.37235954768141966
  max_abs_torque: 22.019253765975876
  min_normal_force_mg: 1.1120268248473513
  max_friction_ratio: 0.30217537941288936
  swing_clearance_mid: 0.16004716725293783
  cost_of_transport: 0.21454944925191208
  torque_cost: 236.57465459047168
  zero_dynamics_eigenvalue: 0.69870862877962903
  impact_friction_ratio: 0.2829275854599112
  liftoff_velocity: 0.43827956406338797
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.63 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 236.571
  max_constraint_violation: 7.54759e-06
  feasible: true
  evaluations: 642
  seconds: 0.30477
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -7.54759e-06
  constraint.eigenvalue: -0.201291
  constraint.phase_velocity: -0.905612
  constraint.torque_q31: -0.988713
  constraint.torque_q32: -0.991045
  constraint.torque_q41: -0.998261
  constraint.torque_q42: -0.978451
  constraint.normal_force: -0.912017
  constraint.friction+: -0.337438
  constraint.friction-: -0.535498
  constraint.clearance: -3.89572e-07
  constraint.clearance_mid: -2.20094
  constraint.swing_descent: -4.53381
  constraint.impact_friction+: -0.849579
  constraint.impact_friction-: -0.305096
  constraint.liftoff: -0.325279
