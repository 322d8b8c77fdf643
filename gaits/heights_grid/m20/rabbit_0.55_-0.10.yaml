format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19314642720578701
  theta_minus: 0.52584523642037628
bezier:
  degree: 5
  coefficients:
    q31: [-0.2006380660852074, 0.039218431635443307, 0.090154682535038, 0.098210461883329034, 0.31944364484027826, 0.42525308085326968]
    q32: [0.42525308085326968, 0.29831245751350699, -0.23391117633968239, -0.92054619977190277, -0.61275069060113574, -0.2006380660852074]
    q41: [0.12395188794128299, -0.060283716822911962, 0, 0, 0.082556050586331808, 0.31015292131665539]
    q42: [0.31015292131665539, 0.78374980340388989, 1.8, 1.8, 1.195094224493491, 0.12395188794128299]
properties:
  dtheta_plus: 1.169692662060476
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.64568461949588096
  speed: 0.8518090463877136
  max_abs_torque: 27.149112706663743
  min_normal_force_mg: 0.19999993093217358
  max_friction_ratio: 0.50004741807502706
  swing_clearance_mid: 0.22730639529738311
  cost_of_transport: 0.17321137490132082
  torque_cost: 99.378313954441296
  zero_dynamics_eigenvalue: 0.38048534630524355
  impact_friction_ratio: 0.27707521300517735
  liftoff_velocity: 0.76337321506019806
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 99.3783
  max_constraint_violation: 9.49157e-06
  feasible: true
  evaluations: 563
  seconds: 0.0908964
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
  constraint.periodicity: 5.54819e-07
  constraint.eigenvalue: -0.519515
  constraint.phase_velocity: -14.6828
  constraint.torque_q31: -0.996833
  constraint.torque_q32: -0.994046
  constraint.torque_q41: -0.999389
  constraint.torque_q42: -0.967241
  constraint.normal_force: -2.35707e-07
  constraint.friction+: 9.49157e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.909193
  constraint.reach: -0.4
  constraint.clearance: 8.24386e-07
  constraint.corner_previous_front: -0.246798
  constraint.corner_current_front: -3.51709
  constraint.clearance_mid: -3.54613
  constraint.swing_descent: -3.50039
  constraint.impact_friction+: -0.748861
  constraint.impact_friction-: -0.214831
  constraint.liftoff: -0.328007
  constraint.speed_min: -1.83936
