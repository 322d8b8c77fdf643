format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36133522692935693
  theta_minus: 0.41627720118543327
bezier:
  degree: 5
  coefficients:
    q31: [-1.0827791806765221, -1.246203047228623, -0.61906163865364827, 0.13808777485515342, -0.21804851632358513, -0.099250693989774375]
    q32: [-0.099250693989774375, -0.28491013656058295, -0.5744248014118517, -0.49831475975680523, -1.4618984941146416, -1.0827791806765221]
    q41: [0.42295075041247487, 0.58308852863703042, 1.7753810574450135e-18, 0, 8.1315162936412833e-20, 0.011118633268559452]
    q42: [0.011118633268559452, 0.1634259345824749, 1.7999997923814788, 1.5655162139273799, 1.6360614021026123, 0.42295075041247487]
properties:
  dtheta_plus: 0.96567178986146207
  step_length: 0.59999999999999998
  step_duration: 1.0374083002763288
  speed: 0.57836437190658807
  max_abs_torque: 48.163727635727213
  min_normal_force_mg: 0.40610947225744748
  max_friction_ratio: 0.49999750646889063
  swing_clearance_mid: 0.22733032935702052
  cost_of_transport: 0.1987491600207629
  torque_cost: 647.74677843925747
  zero_dynamics_eigenvalue: 0.42195440962393027
  impact_friction_ratio: 0.47762812619646167
  liftoff_velocity: 0.45070689738625069
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 647.74
  max_constraint_violation: 9.63443e-06
  feasible: true
  evaluations: 5661
  seconds: 1.22539
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -9.63443e-06
  constraint.eigenvalue: -0.478046
  constraint.phase_velocity: -5.32345
  constraint.torque_q31: -0.939535
  constraint.torque_q32: -0.896898
  constraint.torque_q41: -0.993838
  constraint.torque_q42: -0.983385
  constraint.normal_force: -0.206107
  constraint.friction+: -9.30749e-07
  constraint.friction-: -0.29947
  constraint.torso: -0.00289848
  constraint.clearance: -0.144746
  constraint.clearance_mid: -3.54661
  constraint.swing_descent: -4.87283
  constraint.impact_friction+: -0.882169
  constraint.impact_friction-: -0.0201874
  constraint.liftoff: -0.265454
  constraint.speed_min: -0.927948
