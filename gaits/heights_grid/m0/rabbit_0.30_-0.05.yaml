format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1222389754864343
  theta_minus: 0.2669119079509526
bezier:
  degree: 5
  coefficients:
    q31: [-0.13419383964437526, 0.060601832881809675, 0.10979341930891898, 0.10681954781519296, 0.11282434318025285, 0.053972760616291512]
    q32: [0.053972760616291512, -0.071322626406855952, -0.43259690839674769, -0.71749448299897456, -0.36579818146631765, -0.13419383964437526]
    q41: [0.15891530590189584, -0.047768465521980941, 2.6689809644635991e-18, 2.0879044512463283e-17, 0.24680250548415736, 0.56088387225533609]
    q42: [0.56088387225533609, 0.96255631975118305, 1.8, 1.6508331028195458, 0.80704380082575422, 0.15891530590189584]
properties:
  dtheta_plus: 0.77234321793950889
  step_length: 0.30000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.56316710825739269
  speed: 0.53270156513275368
  max_abs_torque: 11.542120794258578
  min_normal_force_mg: 0.19999575383359747
  max_friction_ratio: 0.38186810017051898
  swing_clearance_mid: 0.19375183913712077
  cost_of_transport: 0.12070388480605604
  torque_cost: 48.226579706247612
  zero_dynamics_eigenvalue: 0.45908188674879624
  impact_friction_ratio: 0.23043840028782417
  liftoff_velocity: 0.68998724948872281
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 48.2263
  max_constraint_violation: 7.22693e-06
  feasible: true
  evaluations: 1224
  seconds: 0.288942
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -6.40685e-06
  constraint.eigenvalue: -0.440918
  constraint.phase_velocity: -5.77665
  constraint.torque_q31: -0.999243
  constraint.torque_q32: -0.994079
  constraint.torque_q41: -0.999409
  constraint.torque_q42: -0.998026
  constraint.normal_force: 7.22693e-06
  constraint.friction+: -0.0236252
  constraint.friction-: -0.176368
  constraint.torso: -0.87951
  constraint.clearance: -3.90008e-07
  constraint.corner_previous_front: -0.602808
  constraint.corner_current_front: -2.413
  constraint.clearance_mid: -2.87504
  constraint.swing_descent: -6.55182
  constraint.impact_friction+: -0.711784
  constraint.impact_friction-: -0.262677
  constraint.liftoff: -0.528872
  constraint.speed_min: -0.775685
