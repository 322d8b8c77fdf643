format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27338386082765076
  theta_minus: 0.2990528013529572
bezier:
  degree: 5
  coefficients:
    q31: [-0.52902544570833621, -0.37157324992680107, -0.079250549478840179, 0.070536088430920574, -0.029221631983831816, 0.15098987506074812]
    q32: [0.15098987506074812, 0.17250182058434393, 0.50259564572948312, -0.79212300146548265, -0.98530265809900375, -0.52902544570833621]
    q41: [0.24766450545718804, 0.13111008284635542, 2.736802754907397e-17, 1.097773944230135e-16, 8.4025668367626594e-19, 0.032507188280235272]
    q42: [0.032507188280235272, 0.15146644395344649, 2.250880763820086e-17, 1.8, 1.2322103441865722, 0.24766450545718804]
properties:
  dtheta_plus: 0.92567199468712802
  step_length: 0.4499999999999999
  step_duration: 1.045875206007407
  speed: 0.43026165781083919
  max_abs_torque: 29.950190330812276
  min_normal_force_mg: 0.92625531599969968
  max_friction_ratio: 0.43412089144849342
  swing_clearance_mid: 0.082202249287225526
  cost_of_transport: 0.17947125002019934
  torque_cost: 383.54109347228501
  zero_dynamics_eigenvalue: 0.63258947463419657
  impact_friction_ratio: 0.3480486371668407
  liftoff_velocity: 0.4327118492149431
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.21 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 383.538
  max_constraint_violation: 3.88899e-06
  feasible: true
  evaluations: 483
  seconds: 0.251313
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.88899e-06
  constraint.eigenvalue: -0.267411
  constraint.phase_velocity: -1.5612
  constraint.torque_q31: -0.960132
  constraint.torque_q32: -0.961659
  constraint.torque_q41: -0.98874
  constraint.torque_q42: -0.988121
  constraint.normal_force: -0.726252
  constraint.friction+: -0.153645
  constraint.friction-: -0.581551
  constraint.clearance: -0.0299897
  constraint.clearance_mid: -0.644045
  constraint.swing_descent: -3.25656
  constraint.impact_friction+: -0.895367
  constraint.impact_friction-: -0.237951
  constraint.liftoff: -0.30251
