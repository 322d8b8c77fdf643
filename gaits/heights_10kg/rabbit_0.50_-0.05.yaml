format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22011046084785213
  theta_minus: 0.42100766391475475
bezier:
  degree: 5
  coefficients:
    q31: [-0.25943855295637419, -0.0095294878762119395, 0.064658670464954299, 0.1051249984869595, 0.26990883615414701, 0.38804711933258096]
    q32: [0.38804711933258096, 0.36483100155818904, -0.15372664696954202, -0.82796617755537727, -0.64845737398909431, -0.25943855295637419]
    q41: [0.16867888557659813, -0.028908639255689011, 1.8812601758518011e-17, 9.7595136182640485e-18, 1.0049198886225019e-17, 0.15594379052390164]
    q42: [0.15594379052390164, 0.44882263978821579, 1.8, 1.8, 1.1696021698604533, 0.16867888557659813]
properties:
  dtheta_plus: 1.1940924850003516
  step_length: 0.5
  step_height: -0.050000000000000003
  step_duration: 0.68606215176189378
  speed: 0.72879694458575972
  max_abs_torque: 19.29951346798115
  min_normal_force_mg: 0.57285753859062738
  max_friction_ratio: 0.50001364819706007
  swing_clearance_mid: 0.21762809075880951
  cost_of_transport: 0.13684893287082217
  torque_cost: 76.376645775997247
  zero_dynamics_eigenvalue: 0.51095098584730958
  impact_friction_ratio: 0.35311321615991198
  liftoff_velocity: 0.65044688138657791
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 76.3767
  max_constraint_violation: 7.81316e-06
  feasible: true
  evaluations: 698
  seconds: 0.181837
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: 6.81327e-08
  constraint.eigenvalue: -0.389049
  constraint.phase_velocity: -10.2407
  constraint.torque_q31: -0.997919
  constraint.torque_q32: -0.997297
  constraint.torque_q41: -0.999147
  constraint.torque_q42: -0.983446
  constraint.normal_force: -0.372858
  constraint.friction+: 7.81316e-06
  constraint.friction-: -0.318302
  constraint.clearance: 9.38523e-07
  constraint.corner_previous_front: -0.61326
  constraint.corner_current_front: -3.15301
  constraint.clearance_mid: -3.35256
  constraint.swing_descent: -2.73801
  constraint.impact_friction+: -0.804434
  constraint.impact_friction-: -0.138505
  constraint.liftoff: -0.344409
