format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26108174543305418
  theta_minus: 0.60187459473999871
bezier:
  degree: 5
  coefficients:
    q31: [-0.09254889365805985, -0.60855090695179526, 0.37336269927750038, 0.28316657234489878, 0.32562095427145321, 0.25839543676650273]
    q32: [0.25839543676650273, -0.44598633227071122, -0.61554786905450731, -0.99929178557828402, -0.073856241331493711, -0.09254889365805985]
    q41: [0.012204433356882831, -0.076027474079403384, 0, 0.56879811426575366, 0.83758244932153969, 1.0362284528538634]
    q42: [1.0362284528538634, 1.2549995366105193, 1.716824814560298, 1.7799431755791053, 9.0698507899312266e-17, 0.012204433356882831]
properties:
  dtheta_plus: 0.50322542420677951
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 1.6117557003404248
  speed: 0.37226485370783668
  max_abs_torque: 98.025385679536669
  min_normal_force_mg: 1.151083081557797
  max_friction_ratio: 0.50000123176837918
  swing_clearance_mid: 0.14817541908651854
  cost_of_transport: 0.44531613364736217
  torque_cost: 5046.4656674091411
  zero_dynamics_eigenvalue: 0.38996501008746753
  impact_friction_ratio: 0.2384454690347578
  liftoff_velocity: 0.36668069146140259
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5046.44
  max_constraint_violation: 9.46171e-06
  feasible: true
  evaluations: 4572
  seconds: 0.769048
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -9.46171e-06
  constraint.eigenvalue: -0.510035
  constraint.phase_velocity: -0.000442646
  constraint.torque_q31: -0.800679
  constraint.torque_q32: -0.940848
  constraint.torque_q41: -0.57348
  constraint.torque_q42: -0.990197
  constraint.normal_force: -0.951123
  constraint.friction+: 1.82029e-06
  constraint.friction-: -0.478467
  constraint.torso: -0.557926
  constraint.contact_pull: 8.21696e-06
  constraint.reach: -0.341996
  constraint.clearance: 2.17682e-07
  constraint.corner_previous_front: 4.71889e-06
  constraint.corner_current_front: -3.28356
  constraint.clearance_mid: -1.96351
  constraint.swing_descent: -6.34303
  constraint.touchdown_forward: -1.29021
  constraint.impact_friction+: -0.718308
  constraint.impact_friction-: -0.254422
  constraint.liftoff: -0.192049
  constraint.speed_min: -0.24104
