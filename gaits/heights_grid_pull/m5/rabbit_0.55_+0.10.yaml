format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39737214658900527
  theta_minus: 0.35473282682877794
bezier:
  degree: 5
  coefficients:
    q31: [-1.1786322620596763, -1.8181935922887678, -0.98336237600726384, 1.0167915915292896, 0.32219318599737579, 0.017621081617063716]
    q32: [0.017621081617063716, -0.5456277594921779, 0.47792275221558628, -1.4768628063629961, -1.5, -1.1786322620596763]
    q41: [0.98936172952754908, 1.3141822010114805, 0, 0, 3.210492601801846e-17, 0.10106498900963549]
    q42: [0.10106498900963549, 0.27637132382596452, 1.8, 1.7663595433662875, 1.8, 0.98936172952754908]
properties:
  dtheta_plus: 0.67826268446078897
  step_length: 0.55000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.3789485095272571
  speed: 0.39885463177196928
  max_abs_torque: 102.9000484270635
  min_normal_force_mg: 0.79197283412402342
  max_friction_ratio: 0.42572130793014135
  swing_clearance_mid: 0.2117635425792323
  cost_of_transport: 0.52582536481846298
  torque_cost: 4682.6297994725901
  zero_dynamics_eigenvalue: 0.4313268465933911
  impact_friction_ratio: 0.079145112848816895
  liftoff_velocity: 0.13350275906957954
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4682.63
  max_constraint_violation: 4.43697e-06
  feasible: true
  evaluations: 6409
  seconds: 1.60043
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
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
  constraint.periodicity: 4.20201e-07
  constraint.eigenvalue: -0.468673
  constraint.phase_velocity: -2.30978
  constraint.torque_q31: -0.855706
  constraint.torque_q32: -0.815515
  constraint.torque_q41: -0.529404
  constraint.torque_q42: -0.973541
  constraint.normal_force: -0.591973
  constraint.friction+: -0.138095
  constraint.friction-: -0.116436
  constraint.torso: 4.43697e-06
  constraint.contact_pull: -0.341208
  constraint.reach: -0.0584954
  constraint.clearance: -5.52505e-08
  constraint.corner_current_back: -4.00288
  constraint.corner_target_near: -3.54213
  constraint.clearance_mid: -3.23527
  constraint.swing_descent: -17.1449
  constraint.touchdown_forward: -2.42784
  constraint.impact_friction+: -0.419543
  constraint.impact_friction-: -0.57734
  constraint.liftoff: -0.144105
  constraint.speed_min: -0.329505
