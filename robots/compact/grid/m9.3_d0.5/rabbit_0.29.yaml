format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20505272422283263
  theta_minus: 0.23441085391172822
bezier:
  degree: 5
  coefficients:
    q31: [-0.35350782569860117, -0.11193827643004295, 0.033286044376840386, -0.017370274399734442, 0.0765616065726102, 0.18152025563228039]
    q32: [0.18152025563228039, 0.16936658171246416, -0.0052794949237983911, -1.0254106334797775, -0.84736637092756706, -0.35350782569860117]
    q41: [0.23821660289563693, -0.00063075719539776309, 4.3374284590279921e-21, 9.3666778391650899e-09, 5.544101729320807e-20, 0.063106906835334486]
    q42: [0.063106906835334486, 0.26022254970898079, 1.4126878066392601, 1.8, 1.3236870218622314, 0.23821660289563693]
properties:
  dtheta_plus: 0.97347246860870751
  step_length: 0.28666666666666663
  step_duration: 0.79149162997165146
  speed: 0.36218534196872565
  max_abs_torque: 13.684718395401269
  min_normal_force_mg: 0.9144822057552342
  max_friction_ratio: 0.30282575373197373
  swing_clearance_mid: 0.14625197375828219
  cost_of_transport: 0.14175948461662619
  torque_cost: 89.639928378249422
  zero_dynamics_eigenvalue: 0.70013992164721273
  impact_friction_ratio: 0.23550385199723556
  liftoff_velocity: 0.37495278315772385
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.5 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.6386
  max_constraint_violation: 5.9553e-06
  feasible: true
  evaluations: 599
  seconds: 0.190341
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
  constraint.periodicity: -5.9553e-06
  constraint.eigenvalue: -0.19986
  constraint.phase_velocity: -1.9589
  constraint.torque_q31: -0.996537
  constraint.torque_q32: -0.993921
  constraint.torque_q41: -0.998896
  constraint.torque_q42: -0.991677
  constraint.normal_force: -0.714477
  constraint.friction+: -0.277314
  constraint.friction-: -0.435143
  constraint.clearance: -3.89909e-07
  constraint.clearance_mid: -2.56712
  constraint.swing_descent: -3.90561
  constraint.impact_friction+: -0.813256
  constraint.impact_friction-: -0.35479
  constraint.liftoff: -0.261157
