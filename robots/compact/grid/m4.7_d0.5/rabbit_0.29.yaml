format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20430428808141307
  theta_minus: 0.23527097363315069
bezier:
  degree: 5
  coefficients:
    q31: [-0.35996751617599293, -0.12246640056913494, 0.018189522329751399, -0.0028249479587092526, 0.079412372110248555, 0.17643640567488644]
    q32: [0.17643640567488644, 0.16463239278233072, -0.077410442600906834, -0.98742820077019211, -0.83364965204175889, -0.35996751617599293]
    q41: [0.24557321120407485, 0.0084682313122017017, 5.9275956557717309e-17, 0.0011249761550438733, 1.1398148448824656e-16, 0.06815442519369197]
    q42: [0.06815442519369197, 0.25836100519859956, 1.4599278231021897, 1.7999999999999998, 1.3087191531010369, 0.24557321120407485]
properties:
  dtheta_plus: 0.98951263435156256
  step_length: 0.28666666666666663
  step_duration: 0.73860200530682052
  speed: 0.38812061787942648
  max_abs_torque: 12.238955249615659
  min_normal_force_mg: 0.79514547725976426
  max_friction_ratio: 0.31459024578539319
  swing_clearance_mid: 0.14840109106248647
  cost_of_transport: 0.12751941395739663
  torque_cost: 73.366104977808959
  zero_dynamics_eigenvalue: 0.69527421551408464
  impact_friction_ratio: 0.24418105257965281
  liftoff_velocity: 0.38383120734902604
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.5 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 73.3652
  max_constraint_violation: 5.09141e-06
  feasible: true
  evaluations: 572
  seconds: 0.178149
  nlopt_status: 3
  settings.step_length: 0.286667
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
  constraint.periodicity: -5.09141e-06
  constraint.eigenvalue: -0.204726
  constraint.phase_velocity: -2.76399
  constraint.torque_q31: -0.996496
  constraint.torque_q32: -0.996349
  constraint.torque_q41: -0.998655
  constraint.torque_q42: -0.993342
  constraint.normal_force: -0.595141
  constraint.friction+: -0.242561
  constraint.friction-: -0.380633
  constraint.clearance: -3.87782e-07
  constraint.clearance_mid: -2.61954
  constraint.swing_descent: -3.94068
  constraint.impact_friction+: -0.820086
  constraint.impact_friction-: -0.345663
  constraint.liftoff: -0.273136
