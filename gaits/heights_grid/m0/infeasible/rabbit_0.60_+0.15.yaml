format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50415847568787986
  theta_minus: 0.34536093577676952
bezier:
  degree: 5
  coefficients:
    q31: [-1.2756979498677656, -2.8223134876068436, 1.2937037779096792, -1.1869008816871103, 0.93566430815978263, 0.019313860461398435]
    q32: [0.019313860461398435, -1.5114504671762343, 1.5, -1.3106832097433094, -1.5, -1.2756979498677656]
    q41: [1.0896384952663687, 1.449109222841813, 0, 3.658545688622894e-11, 0, 0.19865369753733916]
    q42: [0.19865369753733916, 0.52374439883852586, 1.7999999999987832, 1.7999999999807401, 1.799999999961907, 1.0896384952663687]
properties:
  dtheta_plus: 0.2894500564456563
  step_length: 0.60000000000000009
  step_height: 0.14999999999999999
  step_duration: 758904.39970371895
  speed: 7.9061341617500681e-07
  max_abs_torque: 51.276113038847122
  min_normal_force_mg: 0.50170191845775647
  max_friction_ratio: 0.42205807273477558
  swing_clearance_mid: 0.25875922870134749
  cost_of_transport: 0.61314136595492441
  torque_cost: 1728882017.8555305
  zero_dynamics_eigenvalue: 0.37988137694178215
  impact_friction_ratio: 0.21611278742152187
  liftoff_velocity: 0.082568012091040616
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.42978e+08
  max_constraint_violation: 8.58211
  feasible: false
  evaluations: 1647
  seconds: 0.428589
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -0.43606
  constraint.eigenvalue: -0.520119
  constraint.phase_velocity: 8.58211
  constraint.torque_q31: -0.425063
  constraint.torque_q32: -0.946322
  constraint.torque_q41: -0.839054
  constraint.torque_q42: -0.984668
  constraint.normal_force: -0.015854
  constraint.friction+: -0.215878
  constraint.friction-: 2.36692e-05
  constraint.torso: 0.0439566
  constraint.clearance: 0.0949935
  constraint.corner_current_back: -4.68877
  constraint.corner_target_near: -2.50506
  constraint.clearance_mid: -4.17518
  constraint.swing_descent: -26.3726
  constraint.impact_friction+: -0.277481
  constraint.impact_friction-: -0.699954
  constraint.liftoff: -0.193957
  constraint.speed_min: 0.999993
