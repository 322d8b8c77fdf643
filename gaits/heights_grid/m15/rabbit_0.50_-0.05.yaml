format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22057537379120828
  theta_minus: 0.42041706181265326
bezier:
  degree: 5
  coefficients:
    q31: [-0.2573755357883043, -0.0012325305081131721, 0.060483263841720931, 0.076802759076027974, 0.25586318437761285, 0.38573590605255725]
    q32: [0.38573590605255725, 0.36431749662221302, -0.16490156820466906, -0.87438132815347069, -0.67143014028040882, -0.2573755357883043]
    q41: [0.15981354307225648, -0.039862878957671516, 0, 0, 3.9599822605543007e-17, 0.15557553059825643]
    q42: [0.15557553059825643, 0.45625854095355878, 1.8, 1.8, 1.1834540897066421, 0.15981354307225648]
properties:
  dtheta_plus: 1.1884239784156823
  step_length: 0.5
  step_height: -0.050000000000000003
  step_duration: 0.69394776238312372
  speed: 0.72051532853556988
  max_abs_torque: 21.234629397836272
  min_normal_force_mg: 0.60179394245869877
  max_friction_ratio: 0.50001340168428798
  swing_clearance_mid: 0.21662539761756894
  cost_of_transport: 0.14729663235158968
  torque_cost: 82.342468302494694
  zero_dynamics_eigenvalue: 0.50891338669454533
  impact_friction_ratio: 0.33546636572512378
  liftoff_velocity: 0.64834950944891723
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 82.3425
  max_constraint_violation: 8.00859e-06
  feasible: true
  evaluations: 799
  seconds: 0.145019
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 5.63636e-07
  constraint.eigenvalue: -0.391087
  constraint.phase_velocity: -9.73773
  constraint.torque_q31: -0.998005
  constraint.torque_q32: -0.996706
  constraint.torque_q41: -0.999119
  constraint.torque_q42: -0.97996
  constraint.normal_force: -0.401794
  constraint.friction+: 8.00859e-06
  constraint.friction-: -0.347596
  constraint.torso: -0.91723
  constraint.reach: -0.4
  constraint.clearance: 9.8486e-07
  constraint.corner_previous_front: -0.594027
  constraint.corner_current_front: -3.1907
  constraint.clearance_mid: -3.33251
  constraint.swing_descent: -2.67529
  constraint.impact_friction+: -0.792085
  constraint.impact_friction-: -0.15599
  constraint.liftoff: -0.338155
  constraint.speed_min: -1.40172
