format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14510514346461739
  theta_minus: 0.59706823717494717
bezier:
  degree: 5
  coefficients:
    q31: [-0.091729144165017679, 0.12393513625538202, 0.23035033756479184, 0.40455756404604121, 0.41329851583047156, 0.46579207553592517]
    q32: [0.46579207553592517, 0.3776385605880852, -0.10690451240723604, -0.502279853005274, -0.36849147261314696, -0.091729144165017679]
    q41: [0.15082856139329792, -0.0030484877843345859, 0, 1.4000686994505135e-17, 0.29808800287883891, 0.52013288327054152]
    q42: [0.52013288327054152, 0.88101131667132881, 1.8, 1.8, 1.1171232515612, 0.15082856139329792]
properties:
  dtheta_plus: 1.2042356886105914
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.58156511724346338
  speed: 0.94572384706793022
  max_abs_torque: 24.810216334478064
  min_normal_force_mg: 0.19613790388573876
  max_friction_ratio: 0.47424436276943055
  swing_clearance_mid: 0.24205462017502205
  cost_of_transport: 0.15624744695495393
  torque_cost: 94.100413114035817
  zero_dynamics_eigenvalue: 0.32020159794557596
  impact_friction_ratio: 0.28669164488791699
  liftoff_velocity: 0.78483883365361806
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.1002
  max_constraint_violation: 8.55341e-06
  feasible: true
  evaluations: 460
  seconds: 0.0735119
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -8.55341e-06
  constraint.eigenvalue: -0.579798
  constraint.phase_velocity: -21.2219
  constraint.torque_q31: -0.997693
  constraint.torque_q32: -0.997474
  constraint.torque_q41: -0.998272
  constraint.torque_q42: -0.972642
  constraint.normal_force: 6.21996e-06
  constraint.friction+: -0.0299605
  constraint.friction-: -0.168852
  constraint.clearance: -4.52357e-07
  constraint.corner_previous_front: -0.138385
  constraint.corner_current_front: -3.47434
  constraint.clearance_mid: -3.84109
  constraint.swing_descent: -4.83924
  constraint.impact_friction+: -0.852355
  constraint.impact_friction-: -0.301176
  constraint.liftoff: -0.312938
