format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39156768074221443
  theta_minus: 0.38238377631439213
bezier:
  degree: 5
  coefficients:
    q31: [-0.74513121716961805, -0.65562975022071768, -0.15609816809619961, -0.28330447210567528, -0.51895105423516841, -0.0078540528270179821]
    q32: [-0.0078540528270179821, 0.4203319770206605, 0.85260311112380593, -1.4221046987149077, -1.2205992441688371, -0.74513121716961805]
    q41: [0.1902318009085783, 0.40534270195556532, 3.4310805199182687e-16, 1.0685794407869218e-16, 0.68615409223675983, 0.25739736407425906]
    q42: [0.25739736407425906, -0.2246720466779959, 0, 1.6637078031194712, 0.88434833553516201, 0.1902318009085783]
properties:
  dtheta_plus: 1.6759281544898739
  step_length: 0.49499999999999994
  step_duration: 0.80709338357448657
  speed: 0.61331192904558907
  max_abs_torque: 43.837735626106102
  min_normal_force_mg: 0.81589520992397857
  max_friction_ratio: 0.37765153755221226
  swing_clearance_mid: 0.051358054308287715
  cost_of_transport: 0.18582256789408627
  torque_cost: 482.87850592013308
  zero_dynamics_eigenvalue: 0.65309238173127071
  impact_friction_ratio: 0.39614995649340889
  liftoff_velocity: 0.44809507615396371
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.33 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 482.878
  max_constraint_violation: 1.26993e-06
  feasible: true
  evaluations: 428
  seconds: 0.135857
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -1.26993e-06
  constraint.eigenvalue: -0.246908
  constraint.phase_velocity: -6.94579
  constraint.torque_q31: -0.914589
  constraint.torque_q32: -0.98596
  constraint.torque_q41: -0.977734
  constraint.torque_q42: -0.995616
  constraint.normal_force: -0.615895
  constraint.friction+: -0.181413
  constraint.friction-: -0.2604
  constraint.clearance: -3.18965e-06
  constraint.clearance_mid: -0.252635
  constraint.swing_descent: -1.72879
  constraint.impact_friction+: -0.926126
  constraint.impact_friction-: -0.189521
  constraint.liftoff: -0.17366
