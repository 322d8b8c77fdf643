format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25012690767577622
  theta_minus: 0.14098321617966253
bezier:
  degree: 5
  coefficients:
    q31: [-0.84543144327052033, -0.78067012806276814, -0.39002328411450837, 0.11235421577944926, -0.23123594267290323, -0.25225453915767893]
    q32: [-0.25225453915767893, -0.46080239715922217, -0.66572747500004226, -1.4953706543485437, -1.4999970000014908, -0.84543144327052033]
    q41: [0.6293343308059911, 0.47062422337019399, 5.4469595050084208e-15, 0, 2.1719639797560214e-14, 0.22520077029118565]
    q42: [0.22520077029118565, 0.57536754702445059, 1.7999999999998191, 1.7999999999995966, 1.7999999999999763, 0.6293343308059911]
properties:
  dtheta_plus: 0.55884065067162303
  step_length: 0.29999999999999988
  step_height: 0.050000000000000003
  step_duration: 1.0016877182735342
  speed: 0.29949453759607531
  max_abs_torque: 45.402050731787689
  min_normal_force_mg: 0.52954758454486839
  max_friction_ratio: 0.50001743907762009
  swing_clearance_mid: 0.22058131692227123
  cost_of_transport: 0.52290071433130081
  torque_cost: 2080.3900352257147
  zero_dynamics_eigenvalue: 0.56194336817807589
  impact_friction_ratio: 0.039176452960556003
  liftoff_velocity: 0.39992082629727704
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2080.39
  max_constraint_violation: 8.72154e-06
  feasible: true
  evaluations: 2891
  seconds: 0.67457
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 9.9011e-07
  constraint.eigenvalue: -0.338057
  constraint.phase_velocity: -1.00732
  constraint.torque_q31: -0.908385
  constraint.torque_q32: -0.928556
  constraint.torque_q41: -0.920803
  constraint.torque_q42: -0.936754
  constraint.normal_force: -0.329548
  constraint.friction+: 8.72154e-06
  constraint.friction-: -0.490808
  constraint.clearance: 7.9539e-07
  constraint.corner_current_back: -3.77387
  constraint.corner_target_near: -1.82937
  constraint.clearance_mid: -3.41163
  constraint.swing_descent: -20.6944
  constraint.impact_friction+: -0.538763
  constraint.impact_friction-: -0.46047
  constraint.liftoff: -0.463883
