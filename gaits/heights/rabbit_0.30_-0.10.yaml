format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10044528094492822
  theta_minus: 0.30690156801513863
bezier:
  degree: 5
  coefficients:
    q31: [-0.054334929893814721, 0.1232107876984942, 0.075097158011380769, 0.24019108311530457, 0.072928899676469469, -0.0054941272066706404]
    q32: [-0.0054941272066706404, -0.14190677665043858, -0.59188023264401302, -0.52043170929399596, -0.25121246411882364, -0.054334929893814721]
    q41: [0.13732607038848224, -0.066230266703763641, 5.0917268041824129e-19, 0.053021840867181515, 0.53241104627736258, 0.85433816293432763]
    q42: [0.85433816293432763, 1.2392392244961883, 1.8, 1.7092191735706179, 0.77825749338117911, 0.13732607038848224]
properties:
  dtheta_plus: 0.65812486360090106
  step_length: 0.29999999999999993
  step_height: -0.10000000000000001
  step_duration: 0.5941637538267629
  speed: 0.50491131117949228
  max_abs_torque: 18.61599800223108
  min_normal_force_mg: 0.19886493068042935
  max_friction_ratio: 0.26060554172611766
  swing_clearance_mid: 0.20891890561298698
  cost_of_transport: 0.18897734138243183
  torque_cost: 95.911258294361829
  zero_dynamics_eigenvalue: 0.3429884752700077
  impact_friction_ratio: 0.18181585234313358
  liftoff_velocity: 0.69847121885112817
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 95.9108
  max_constraint_violation: 3.98185e-06
  feasible: true
  evaluations: 1003
  seconds: 0.164606
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: -3.98185e-06
  constraint.eigenvalue: -0.557012
  constraint.phase_velocity: -4.84885
  constraint.torque_q31: -0.999077
  constraint.torque_q32: -0.996625
  constraint.torque_q41: -0.984598
  constraint.torque_q42: -0.996902
  constraint.normal_force: 1.18977e-06
  constraint.friction+: -0.0839948
  constraint.friction-: -0.156004
  constraint.clearance: -1.34092e-10
  constraint.corner_previous_front: -0.327924
  constraint.corner_current_front: -2.53077
  constraint.clearance_mid: -3.17838
  constraint.swing_descent: -8.36563
  constraint.impact_friction+: -0.769205
  constraint.impact_friction-: -0.411439
  constraint.liftoff: -0.484381
