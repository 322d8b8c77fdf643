format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27573335851132857
  theta_minus: 0.29410758784781693
bezier:
  degree: 5
  coefficients:
    q31: [-0.51427940229234781, -0.40279308172031875, -0.07089051235865701, -0.033656428418271156, 0.0094625099454147196, 0.15301669068793972]
    q32: [0.15301669068793972, 0.13701074848165179, 0.55268959260478079, -0.84275325034859316, -0.90926089803765664, -0.51427940229234781]
    q41: [0.21061204748136414, 0.21192955210227965, 5.5750950966490303e-20, 0, 0, 0.032008676192974268]
    q42: [0.032008676192974268, 0.23246790406920212, 3.5246523344528043e-17, 1.4085385795735825, 1.0424773425618175, 0.21061204748136414]
properties:
  dtheta_plus: 1.0496952563187865
  step_length: 0.37
  step_duration: 0.87391293380139401
  speed: 0.42338313771207603
  max_abs_torque: 17.091294569683207
  min_normal_force_mg: 0.63021303608702239
  max_friction_ratio: 0.44411527823171421
  swing_clearance_mid: 0.049384358590486122
  cost_of_transport: 0.091716636887169523
  torque_cost: 148.07360909467081
  zero_dynamics_eigenvalue: 0.62974499147069862
  impact_friction_ratio: 0.30384858758228439
  liftoff_velocity: 0.36399618612245083
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.5 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 148.072
  max_constraint_violation: 4.38404e-06
  feasible: true
  evaluations: 531
  seconds: 0.165685
  nlopt_status: 3
  settings.step_length: 0.37
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.38404e-06
  constraint.eigenvalue: -0.270255
  constraint.phase_velocity: -2.85125
  constraint.torque_q31: -0.987017
  constraint.torque_q32: -0.990727
  constraint.torque_q41: -0.995009
  constraint.torque_q42: -0.99909
  constraint.normal_force: -0.430211
  constraint.friction+: -0.0982392
  constraint.friction-: -0.408888
  constraint.clearance: 8.00979e-07
  constraint.clearance_mid: -0.204497
  constraint.swing_descent: -2.26512
  constraint.impact_friction+: -0.864809
  constraint.impact_friction-: -0.28336
  constraint.liftoff: -0.228573
