format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27205278993044857
  theta_minus: 0.30064234671729179
bezier:
  degree: 5
  coefficients:
    q31: [-0.49751528501805492, -0.34606986457170924, -0.039406862301213035, 0.007701939438945999, 0.017515538207923557, 0.18805085992193832]
    q32: [0.18805085992193832, 0.21470106080183174, 0.55316551424893501, -0.87950338076172707, -0.91218597235867549, -0.49751528501805492]
    q41: [0.26160747389463612, 0.18063369292710596, 3.3279909735911056e-17, 4.5155853131832063e-17, 2.8039268989191044e-16, 0.035865457310130362]
    q42: [0.035865457310130362, 0.17105101884694968, 8.8774302620592578e-18, 1.8, 1.159582802728375, 0.26160747389463612]
properties:
  dtheta_plus: 0.92078655378669438
  step_length: 0.45000000000000001
  step_duration: 1.0399467327325445
  speed: 0.4327144706898482
  max_abs_torque: 29.437203685438355
  min_normal_force_mg: 0.74982124207890999
  max_friction_ratio: 0.46617864796423281
  swing_clearance_mid: 0.080260065169356687
  cost_of_transport: 0.17561834452588387
  torque_cost: 396.92491160365876
  zero_dynamics_eigenvalue: 0.62433109071649706
  impact_friction_ratio: 0.35688129558242171
  liftoff_velocity: 0.42268228363672938
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.42 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 396.92
  max_constraint_violation: 6.76492e-06
  feasible: true
  evaluations: 533
  seconds: 0.254428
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
  constraint.periodicity: -6.76492e-06
  constraint.eigenvalue: -0.275669
  constraint.phase_velocity: -1.52579
  constraint.torque_q31: -0.961486
  constraint.torque_q32: -0.972861
  constraint.torque_q41: -0.988173
  constraint.torque_q42: -0.99089
  constraint.normal_force: -0.549815
  constraint.friction+: -0.100339
  constraint.friction-: -0.562847
  constraint.clearance: -0.0286141
  constraint.clearance_mid: -0.605201
  constraint.swing_descent: -3.31577
  constraint.impact_friction+: -0.90121
  constraint.impact_friction-: -0.228974
  constraint.liftoff: -0.280673
