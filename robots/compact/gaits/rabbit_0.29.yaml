format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20345025139867606
  theta_minus: 0.23626474824949298
bezier:
  degree: 5
  coefficients:
    q31: [-0.37180447696550301, -0.14299381940623709, -0.00075735960464508648, 0.019718357782302656, 0.080307587350931922, 0.16573436229720045]
    q32: [0.16573436229720045, 0.15154621116253841, -0.14495707992939424, -0.93522050403064305, -0.8177919195301071, -0.37180447696550301]
    q41: [0.25417838066344711, 0.023449011420881405, 4.3286877378432946e-17, 4.2095628740614066e-17, 4.2934406030425985e-19, 0.074945596737730644]
    q42: [0.074945596737730644, 0.25952522136357031, 1.4931826464708347, 1.8, 1.2873786184058129, 0.25417838066344711]
properties:
  dtheta_plus: 1.0060466747155461
  step_length: 0.28666666666666668
  step_duration: 0.68918229768775752
  speed: 0.41595187170136011
  max_abs_torque: 10.477147047702717
  min_normal_force_mg: 0.69128176324834723
  max_friction_ratio: 0.32836925069287054
  swing_clearance_mid: 0.15005915173191539
  cost_of_transport: 0.11305130136426828
  torque_cost: 60.256383886832587
  zero_dynamics_eigenvalue: 0.68573640437840633
  impact_friction_ratio: 0.25656797064671122
  liftoff_velocity: 0.39203253482089673
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact (step 0.286667 m, degree 5, started from rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 60.2555
  max_constraint_violation: 5.67511e-06
  feasible: true
  evaluations: 581
  seconds: 0.177846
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
  constraint.periodicity: -5.67511e-06
  constraint.eigenvalue: -0.214264
  constraint.phase_velocity: -3.77722
  constraint.torque_q31: -0.995869
  constraint.torque_q32: -0.998061
  constraint.torque_q41: -0.998453
  constraint.torque_q42: -0.995121
  constraint.normal_force: -0.491277
  constraint.friction+: -0.206275
  constraint.friction-: -0.332924
  constraint.clearance: -4.52342e-07
  constraint.clearance_mid: -2.65998
  constraint.swing_descent: -3.95215
  constraint.impact_friction+: -0.829695
  constraint.impact_friction-: -0.332658
  constraint.liftoff: -0.285399
