format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12525447838442394
  theta_minus: 0.65022232986350148
bezier:
  degree: 5
  coefficients:
    q31: [-0.077065420019708258, 0.15580465736197724, 0.057665674588096898, 0.35568872141141061, 0.32774296231186073, 0.38685580434412559]
    q32: [0.38685580434412559, 0.30945157249786004, -0.48780100129182624, -0.4389013740616417, -0.4005013269376641, -0.077065420019708258]
    q41: [0.13097927882891361, -0.081656659043935431, 3.8674280291990074e-17, 0.18424691794233639, 0.53300255419478582, 0.75409044659709679]
    q42: [0.75409044659709679, 1.0587153308826631, 1.8, 1.8, 1.2461269158660038, 0.13097927882891361]
properties:
  dtheta_plus: 1.0801699457163707
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.60407270673979174
  speed: 0.91048642632502863
  max_abs_torque: 38.573629034719517
  min_normal_force_mg: 0.19882227431238206
  max_friction_ratio: 0.33694492980032137
  swing_clearance_mid: 0.24196966383684784
  cost_of_transport: 0.25128883676983338
  torque_cost: 201.94008402116143
  zero_dynamics_eigenvalue: 0.26921651688476245
  impact_friction_ratio: 0.21682376686368357
  liftoff_velocity: 0.71929325315664983
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 201.94
  max_constraint_violation: 6.46679e-06
  feasible: true
  evaluations: 648
  seconds: 0.148624
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -6.46679e-06
  constraint.eigenvalue: -0.630783
  constraint.phase_velocity: -17.2052
  constraint.torque_q31: -0.99492
  constraint.torque_q32: -0.987968
  constraint.torque_q41: -0.991754
  constraint.torque_q42: -0.93387
  constraint.normal_force: 4.27916e-06
  constraint.friction+: -0.0699449
  constraint.friction-: -0.111622
  constraint.clearance: -4.31457e-08
  constraint.corner_previous_front: -0.0142655
  constraint.corner_current_front: -3.84802
  constraint.clearance_mid: -3.83939
  constraint.swing_descent: -5.44194
  constraint.impact_friction+: -0.700546
  constraint.impact_friction-: -0.276746
  constraint.liftoff: -0.259163
