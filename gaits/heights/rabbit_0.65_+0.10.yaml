format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47189570918530777
  theta_minus: 0.42423936470118273
bezier:
  degree: 5
  coefficients:
    q31: [-1.5619229587397285, -2.8677309098529831, -1.1858265903931589, 0.84922763018064062, 0.35466698187871093, -0.20761906069039293]
    q32: [-0.20761906069039293, -1.3034063181647919, -0.068886922982058063, -1.2566622294279071, -1.5, -1.5619229587397285]
    q41: [0.98005449910884157, 1.5185698234232023, 0, 0.38073892552327732, 0, 0.063716850783151313]
    q42: [0.063716850783151313, 0.22815417886373762, 1.8, 1.7951562922399522, 1.8, 0.98005449910884157]
properties:
  dtheta_plus: 0.65444575459985388
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.3306518990691267
  speed: 0.48848237503340669
  max_abs_torque: 69.263113575492838
  min_normal_force_mg: 0.56376759818251954
  max_friction_ratio: 0.37967808669095199
  swing_clearance_mid: 0.19997910588703582
  cost_of_transport: 0.59553082017244829
  torque_cost: 3951.176811426632
  zero_dynamics_eigenvalue: 0.32813632848865298
  impact_friction_ratio: 0.068831476046731455
  liftoff_velocity: 0.1302496463368143
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3951.17
  max_constraint_violation: 2.02988e-06
  feasible: true
  evaluations: 2771
  seconds: 0.440576
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -2.02988e-06
  constraint.eigenvalue: -0.571864
  constraint.phase_velocity: -5.88825
  constraint.torque_q31: -0.788671
  constraint.torque_q32: -0.939812
  constraint.torque_q41: -0.838555
  constraint.torque_q42: -0.991197
  constraint.normal_force: -0.363767
  constraint.friction+: -0.149484
  constraint.friction-: -0.258699
  constraint.clearance: 2.18991e-13
  constraint.corner_current_back: -3.8139
  constraint.corner_target_near: -1.79182
  constraint.clearance_mid: -2.99958
  constraint.swing_descent: -14.2606
  constraint.impact_friction+: -0.667253
  constraint.impact_friction-: -0.529915
  constraint.liftoff: -0.126878
