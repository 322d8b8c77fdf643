format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17469731020598273
  theta_minus: 0.62738887367983387
bezier:
  degree: 5
  coefficients:
    q31: [-0.17537442564629635, 0.058603108964420947, 0.13772782107166512, 0.24511425829255876, 0.38576002180406249, 0.5036588468787434]
    q32: [0.5036588468787434, 0.397550528861774, -0.1581688275113616, -0.74287764736200412, -0.54826490778487658, -0.17537442564629635]
    q41: [0.13208486009330858, -0.036963905754305082, 0, 5.2925093468841444e-17, 0.18837163853402869, 0.37819068281486229]
    q42: [0.37819068281486229, 0.78576377236604844, 1.8, 1.8, 1.2391867007721558, 0.13208486009330858]
properties:
  dtheta_plus: 1.2443289926993784
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 0.61451861108116923
  speed: 0.9763740091522608
  max_abs_torque: 33.304599163916308
  min_normal_force_mg: 0.19820582243854817
  max_friction_ratio: 0.48203765191094278
  swing_clearance_mid: 0.23970259614063094
  cost_of_transport: 0.17665082590164319
  torque_cost: 106.90843906538606
  zero_dynamics_eigenvalue: 0.32295157446456108
  impact_friction_ratio: 0.27939923919621962
  liftoff_velocity: 0.78787877337221612
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.908
  max_constraint_violation: 6.9577e-06
  feasible: true
  evaluations: 511
  seconds: 0.0807225
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: -6.6312e-06
  constraint.eigenvalue: -0.577048
  constraint.phase_velocity: -21.2186
  constraint.torque_q31: -0.996526
  constraint.torque_q32: -0.993977
  constraint.torque_q41: -0.998913
  constraint.torque_q42: -0.950702
  constraint.normal_force: 6.9577e-06
  constraint.friction+: -0.00427327
  constraint.friction-: -0.166302
  constraint.clearance: -3.43532e-07
  constraint.corner_previous_front: -0.138163
  constraint.corner_current_front: -3.6432
  constraint.clearance_mid: -3.79405
  constraint.swing_descent: -4.11123
  constraint.impact_friction+: -0.75065
  constraint.impact_friction-: -0.212464
  constraint.liftoff: -0.297465
