format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31110689971458344
  theta_minus: 0.32473801864658708
bezier:
  degree: 5
  coefficients:
    q31: [-0.57075235298116345, -0.52935846400928821, -0.062583159694200766, -0.056715812880981993, -0.012710705285770526, 0.15412119891402157]
    q32: [0.15412119891402157, 0.099434919125628296, 0.77114024666428704, -0.83044091821875543, -0.96723955807113704, -0.57075235298116345]
    q41: [0.19229898948891666, 0.32100383731577109, 6.3341229074522583e-17, 0, 2.6154143926266045e-17, 0.029128811160636196]
    q42: [0.029128811160636196, 0.29379548486975438, 1.1779983963388664e-17, 1.280134645566406, 0.97206431202218035, 0.19229898948891666]
properties:
  dtheta_plus: 1.0407753093495442
  step_length: 0.41166666666666663
  step_duration: 0.98919846536183931
  speed: 0.41616185334060635
  max_abs_torque: 22.941326039794021
  min_normal_force_mg: 0.53856612710601703
  max_friction_ratio: 0.55658700693512353
  swing_clearance_mid: 0.052965710795508325
  cost_of_transport: 0.10204504425529749
  torque_cost: 268.70996365687279
  zero_dynamics_eigenvalue: 0.58554286422374102
  impact_friction_ratio: 0.32569494192410364
  liftoff_velocity: 0.36887171517034167
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.5 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 268.707
  max_constraint_violation: 5.12108e-06
  feasible: true
  evaluations: 702
  seconds: 0.222646
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -5.12108e-06
  constraint.eigenvalue: -0.314457
  constraint.phase_velocity: -2.11965
  constraint.torque_q31: -0.976608
  constraint.torque_q32: -0.98281
  constraint.torque_q41: -0.990921
  constraint.torque_q42: -0.9992
  constraint.normal_force: -0.338563
  constraint.friction+: -0.0233791
  constraint.friction-: -0.432535
  constraint.clearance: 7.79469e-07
  constraint.clearance_mid: -0.291847
  constraint.swing_descent: -2.18308
  constraint.impact_friction+: -0.880187
  constraint.impact_friction-: -0.26082
  constraint.liftoff: -0.210566
