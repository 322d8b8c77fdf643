format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30443574596757822
  theta_minus: 0.21573873204176156
bezier:
  degree: 5
  coefficients:
    q31: [-0.91111091217998763, -0.92800284723627735, -0.44052641431090711, 0.31405508819064792, -0.1816148226061256, -0.16431222471231136]
    q32: [-0.16431222471231136, -0.35899417954093238, -0.39116954142676053, -1.0413468126678969, -1.5, -0.91111091217998763]
    q41: [0.59730394889610505, 0.5342715238236615, 1.360402675926187e-19, 4.424112292636883e-14, 2.1149260728131613e-16, 0.14405552997943205]
    q42: [0.14405552997943205, 0.39646943619165192, 1.7999999999999743, 1.8, 1.7999999999999867, 0.59730394889610505]
properties:
  dtheta_plus: 0.6803548974422452
  step_length: 0.40000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.1756790144572928
  speed: 0.34022891884707551
  max_abs_torque: 48.636997942541441
  min_normal_force_mg: 0.7598199977362623
  max_friction_ratio: 0.40642690756432531
  swing_clearance_mid: 0.21480196304464172
  cost_of_transport: 0.35461726828062423
  torque_cost: 1740.6451638105484
  zero_dynamics_eigenvalue: 0.55686394403021178
  impact_friction_ratio: 0.16705662953275471
  liftoff_velocity: 0.34242580962473335
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1740.64
  max_constraint_violation: 2.8931e-06
  feasible: true
  evaluations: 1430
  seconds: 0.34396
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: -2.8931e-06
  constraint.eigenvalue: -0.343136
  constraint.phase_velocity: -0.908506
  constraint.torque_q31: -0.896075
  constraint.torque_q32: -0.938084
  constraint.torque_q41: -0.912246
  constraint.torque_q42: -0.968552
  constraint.normal_force: -0.559819
  constraint.friction+: -0.0710978
  constraint.friction-: -0.404295
  constraint.torso: -0.403024
  constraint.clearance: -2.00033e-08
  constraint.corner_current_back: -4.21568
  constraint.corner_target_near: -0.299919
  constraint.clearance_mid: -3.29604
  constraint.swing_descent: -14.1272
  constraint.impact_friction+: -0.657939
  constraint.impact_friction-: -0.328393
  constraint.liftoff: -0.334559
  constraint.speed_min: -0.13412
