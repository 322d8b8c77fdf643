format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25765405318623646
  theta_minus: 0.44867015618071637
bezier:
  degree: 5
  coefficients:
    q31: [-0.35247194539533261, -0.13802175824275428, 0.0044193150221677286, 0.096697313388962786, 0.22566375528681556, 0.41892131416389311]
    q32: [0.41892131416389311, 0.43397822588551793, -0.022711891661170491, -0.83057842473236676, -0.76279748206094988, -0.35247194539533261]
    q41: [0.17478034698100517, 0.018763502959268957, 1.5583685693805016e-17, 5.4280359419338125e-17, 3.2069514415995065e-17, 0.044642246596459476]
    q42: [0.044642246596459476, 0.22446420406718287, 1.6568922716110548, 1.7999999999999998, 1.2197643663683719, 0.17478034698100517]
properties:
  dtheta_plus: 1.1620259725947124
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.80506123088277148
  speed: 0.68317784896548805
  max_abs_torque: 20.198265615467033
  min_normal_force_mg: 0.65578546816928196
  max_friction_ratio: 0.5000111172209557
  swing_clearance_mid: 0.20866831731892815
  cost_of_transport: 0.14145197855613673
  torque_cost: 113.52052212122575
  zero_dynamics_eigenvalue: 0.49645899162511509
  impact_friction_ratio: 0.38853845146436933
  liftoff_velocity: 0.60451911225157251
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 113.521
  max_constraint_violation: 7.26347e-06
  feasible: true
  evaluations: 698
  seconds: 0.16693
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: 6.43423e-07
  constraint.eigenvalue: -0.403541
  constraint.phase_velocity: -7.94049
  constraint.torque_q31: -0.993919
  constraint.torque_q32: -0.996188
  constraint.torque_q41: -0.999072
  constraint.torque_q42: -0.981868
  constraint.normal_force: -0.455786
  constraint.friction+: 7.26347e-06
  constraint.friction-: -0.314059
  constraint.torso: -0.908127
  constraint.clearance: 1.15353e-06
  constraint.corner_previous_front: -0.774467
  constraint.corner_current_front: -2.99067
  constraint.clearance_mid: -3.17337
  constraint.swing_descent: -2.31127
  constraint.impact_friction+: -0.82822
  constraint.impact_friction-: -0.103895
  constraint.liftoff: -0.310625
  constraint.speed_min: -1.27726
