format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19314643522900507
  theta_minus: 0.52584523138448969
bezier:
  degree: 5
  coefficients:
    q31: [-0.20063802247783541, 0.039217955770034785, 0.090154585199160517, 0.098211013376072229, 0.31944382061979104, 0.42525311127755305]
    q32: [0.42525311127755305, 0.29831226587506543, -0.23391151579608011, -0.9205451205003814, -0.61275041983785061, -0.20063802247783541]
    q41: [0.12395193943005729, -0.060283144697133181, 0, 1.3058561364031739e-17, 0.082556145217772353, 0.31015300514626981]
    q42: [0.31015300514626981, 0.78374982591570497, 1.8, 1.8, 1.1950945208971191, 0.12395193943005729]
properties:
  dtheta_plus: 1.1696923905304151
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.64568445259375851
  speed: 0.85180926657071032
  max_abs_torque: 27.149117800267437
  min_normal_force_mg: 0.19999993119651363
  max_friction_ratio: 0.50004741816172116
  swing_clearance_mid: 0.22730643326035452
  cost_of_transport: 0.17321133906396285
  torque_cost: 99.378313837508486
  zero_dynamics_eigenvalue: 0.38048551073506726
  impact_friction_ratio: 0.27707529114704615
  liftoff_velocity: 0.76337300120619733
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 99.3783
  max_constraint_violation: 9.49159e-06
  feasible: true
  evaluations: 563
  seconds: 0.106264
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 5.5476e-07
  constraint.eigenvalue: -0.519514
  constraint.phase_velocity: -14.6829
  constraint.torque_q31: -0.996833
  constraint.torque_q32: -0.994046
  constraint.torque_q41: -0.999389
  constraint.torque_q42: -0.967241
  constraint.normal_force: -2.35939e-07
  constraint.friction+: 9.49159e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.909193
  constraint.reach: -0.4
  constraint.clearance: 8.24383e-07
  constraint.corner_previous_front: -0.246798
  constraint.corner_current_front: -3.51709
  constraint.clearance_mid: -3.54613
  constraint.swing_descent: -3.50039
  constraint.impact_friction+: -0.748861
  constraint.impact_friction-: -0.214831
  constraint.liftoff: -0.328007
  constraint.speed_min: -1.83936
