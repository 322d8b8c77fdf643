format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33932697516254706
  theta_minus: 0.50180672347907751
bezier:
  degree: 5
  coefficients:
    q31: [-0.64516003470043515, -0.72873177903447273, -0.014677361281905185, 0.011940402520828119, 0.063656812102221849, 0.27649620685192899]
    q32: [0.27649620685192899, 0.055193524084339862, 0.7398113353930309, -0.89678871657663384, -1.0272662822873273, -0.64516003470043515]
    q41: [0.17965575308332077, 0.24113877890913546, 6.7855809404542e-18, 0, 1.3238786152405813e-16, 0.018610667261841678]
    q42: [0.018610667261841678, 0.27678218708125812, 0.13789792043256849, 1.8, 1.2045615490395833, 0.17965575308332077]
properties:
  dtheta_plus: 0.93643649050111011
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.0945904949982759
  speed: 0.59382938456908829
  max_abs_torque: 33.961054848630759
  min_normal_force_mg: 0.50711902000326103
  max_friction_ratio: 0.49999998892965841
  swing_clearance_mid: 0.12059605274681173
  cost_of_transport: 0.14281839828301857
  torque_cost: 457.35350381073908
  zero_dynamics_eigenvalue: 0.41861769471502386
  impact_friction_ratio: 0.45327323240055267
  liftoff_velocity: 0.5174285814920897
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 457.352
  max_constraint_violation: 2.4856e-06
  feasible: true
  evaluations: 751
  seconds: 0.128454
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.4856e-06
  constraint.eigenvalue: -0.481382
  constraint.phase_velocity: -4.14525
  constraint.torque_q31: -0.948791
  constraint.torque_q32: -0.98148
  constraint.torque_q41: -0.998123
  constraint.torque_q42: -0.994869
  constraint.normal_force: -0.307118
  constraint.friction+: -8.01441e-08
  constraint.friction-: -0.362665
  constraint.clearance: -6.21496e-09
  constraint.corner_previous_front: -0.588002
  constraint.corner_current_front: -1.60818
  constraint.clearance_mid: -1.41192
  constraint.swing_descent: -2.00808
  constraint.impact_friction+: -0.868244
  constraint.impact_friction-: -0.0425589
  constraint.liftoff: -0.253257
