format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23699966678251322
  theta_minus: 0.27070347317769239
bezier:
  degree: 5
  coefficients:
    q31: [-0.42073184328859298, -0.22574880592068411, -0.025874432594351435, -0.006788469310998059, 0.064526306428417793, 0.19662799532670736]
    q32: [0.19662799532670736, 0.24117232579980008, 0.3738983678076776, -0.904779605863132, -0.7937256448703327, -0.42073184328859298]
    q41: [0.26866305266437424, 0.11883189759679375, 7.3203610061536723e-21, 0, 0, 0.049349655354184813]
    q42: [0.049349655354184813, 0.16998394436422853, 0.22557076605356927, 1.8, 1.1185110912137126, 0.26866305266437424]
properties:
  dtheta_plus: 0.94281133990090216
  step_length: 0.40000000000000002
  step_duration: 0.93084644030460373
  speed: 0.42971642011018146
  max_abs_torque: 20.018161578501605
  min_normal_force_mg: 0.86704211444699908
  max_friction_ratio: 0.37167448968183187
  swing_clearance_mid: 0.085742737836596639
  cost_of_transport: 0.15768376841879703
  torque_cost: 225.95469280179211
  zero_dynamics_eigenvalue: 0.66838513259647692
  impact_friction_ratio: 0.34710429701184248
  liftoff_velocity: 0.43002569277975522
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.63 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 225.952
  max_constraint_violation: 5.34445e-06
  feasible: true
  evaluations: 586
  seconds: 0.281529
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -5.34445e-06
  constraint.eigenvalue: -0.231615
  constraint.phase_velocity: -1.77821
  constraint.torque_q31: -0.98219
  constraint.torque_q32: -0.992275
  constraint.torque_q41: -0.994879
  constraint.torque_q42: -0.993482
  constraint.normal_force: -0.667039
  constraint.friction+: -0.197966
  constraint.friction-: -0.475692
  constraint.clearance: -4.50535e-07
  constraint.clearance_mid: -0.714855
  constraint.swing_descent: -3.57867
  constraint.impact_friction+: -0.894737
  constraint.impact_friction-: -0.238913
  constraint.liftoff: -0.312545
