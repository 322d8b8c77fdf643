format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30044743479816755
  theta_minus: 0.33935728923469316
bezier:
  degree: 5
  coefficients:
    q31: [-0.64502416365545145, -0.55557099797012233, -0.24189572115092309, 0.1815629430175893, -0.021502764841034732, 0.14437243333943273]
    q32: [0.14437243333943273, 0.10389029167291909, -0.25858710326170803, -0.62845590281076125, -1.1186887845986284, -0.64502416365545145]
    q41: [0.32120651228422659, 0.23928156419383492, 1.0852609636695723e-21, 3.1763735522036263e-21, 3.2822526706104138e-21, 0.022022766360179559]
    q42: [0.022022766360179559, 0.15182249192263134, 1.7364081385544552, 1.756481610667054, 1.4750974072026077, 0.32120651228422659]
properties:
  dtheta_plus: 0.92617646146893151
  step_length: 0.5
  step_duration: 1.0547437610584625
  speed: 0.47404878650169702
  max_abs_torque: 36.722122541212606
  min_normal_force_mg: 0.64273025637208303
  max_friction_ratio: 0.4999884807253514
  swing_clearance_mid: 0.21377509209471152
  cost_of_transport: 0.19190973498948508
  torque_cost: 454.92844519153613
  zero_dynamics_eigenvalue: 0.5581961620123389
  impact_friction_ratio: 0.38573672618856231
  liftoff_velocity: 0.45682272867204854
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 454.927
  max_constraint_violation: 1.80981e-06
  feasible: true
  evaluations: 3281
  seconds: 0.800459
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.80981e-06
  constraint.eigenvalue: -0.341804
  constraint.phase_velocity: -2.70596
  constraint.torque_q31: -0.963744
  constraint.torque_q32: -0.940066
  constraint.torque_q41: -0.990748
  constraint.torque_q42: -0.974521
  constraint.normal_force: -0.442729
  constraint.friction+: -7.03655e-06
  constraint.friction-: -0.364033
  constraint.torso: -0.649746
  constraint.clearance: -0.0937572
  constraint.clearance_mid: -3.2755
  constraint.swing_descent: -4.39981
  constraint.impact_friction+: -0.826388
  constraint.impact_friction-: -0.106607
  constraint.liftoff: -0.301429
  constraint.speed_min: -0.580176
