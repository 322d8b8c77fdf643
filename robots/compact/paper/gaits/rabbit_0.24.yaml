format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 10
  load_position: 0.17999999999999999
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17412025553230359
  theta_minus: 0.20106565229826717
bezier:
  degree: 5
  coefficients:
    q31: [-0.31641701696001528, -0.058593630297880006, 0.040889107930401569, 0.0023625246745986135, 0.070668283778484386, 0.11769923299001354]
    q32: [0.11769923299001354, 0.06679566339758336, -0.29047475004542328, -0.96406423992809498, -0.81883119094376389, -0.31641701696001528]
    q41: [0.24447898784520336, -0.049391305963237347, 4.1187188818477168e-17, 0, 1.1736234407271409e-16, 0.13652370466988406]
    q42: [0.13652370466988406, 0.38195082778896949, 1.8, 1.8, 1.3952313842299178, 0.24447898784520336]
properties:
  dtheta_plus: 0.8900507640598847
  step_length: 0.24499999999999994
  step_duration: 0.66719213564845337
  speed: 0.36721056335875574
  max_abs_torque: 16.021438459952858
  min_normal_force_mg: 0.73221573117213246
  max_friction_ratio: 0.28820772790371563
  swing_clearance_mid: 0.17512213690958298
  cost_of_transport: 0.16283225169815196
  torque_cost: 71.084816752770564
  zero_dynamics_eigenvalue: 0.71545860177383236
  impact_friction_ratio: 0.20827360585533053
  liftoff_velocity: 0.39640042552412674
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact/paper --design-load 10 (step 0.245 m, degree 5, started from rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: e4d74ab-dirty
  date: 2026-12-22T08:18:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 71.0849
  max_constraint_violation: 4.72535e-07
  feasible: true
  evaluations: 582
  seconds: 0.102455
  nlopt_status: 3
  settings.step_length: 0.245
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
  constraint.periodicity: 4.72535e-07
  constraint.eigenvalue: -0.184541
  constraint.phase_velocity: -2.77406
  constraint.torque_q31: -0.997528
  constraint.torque_q32: -0.997808
  constraint.torque_q41: -0.999471
  constraint.torque_q42: -0.988592
  constraint.normal_force: -0.532217
  constraint.friction+: -0.283475
  constraint.friction-: -0.386382
  constraint.clearance: 3.76326e-07
  constraint.clearance_mid: -3.27127
  constraint.swing_descent: -5.25649
  constraint.impact_friction+: -0.791293
  constraint.impact_friction-: -0.383497
  constraint.liftoff: -0.322598
