format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: 0.024077424151386008
  theta_minus: 0.55283232232988555
bezier:
  degree: 5
  coefficients:
    q31: [0.080580524473941303, 0.74600986786391543, -0.05963445918208992, 0.43666473784039866, 0.07918653364786675, 0.1703633543955371]
    q32: [0.1703633543955371, 0.50681366287791485, -0.8211560472410564, -0.22786820114726189, -0.31323147350684999, 0.080580524473941303]
    q41: [0.11635285158749883, -0.19892110386575132, 4.0471438792318152e-09, 0, 0.68532395128158285, 0.9942969881013064]
    q42: [0.9942969881013064, 1.2893227112398831, 1.7999999998662626, 1.8, 1.0163357653498035, 0.11635285158749883]
properties:
  dtheta_plus: 1.583460170398366
  step_length: 0.34999999999999998
  step_height: -0.20000000000000001
  step_duration: 1.3825395676822907
  speed: 0.25315731150229936
  max_abs_torque: 9286.0678653990817
  min_normal_force_mg: -12.796888158956021
  max_friction_ratio: 80.884976998792695
  swing_clearance_mid: 0.24330930908416784
  cost_of_transport: 3.5882769402499779
  torque_cost: 160835.68171196885
  zero_dynamics_eigenvalue: 0.0019603128518189835
  impact_friction_ratio: 0.050523302542156631
  liftoff_velocity: 1.2494279732397642
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.73456e+07
  max_constraint_violation: 152.967
  feasible: false
  evaluations: 287
  seconds: 0.0652908
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: 4.08145
  constraint.eigenvalue: -0.89804
  constraint.phase_velocity: 1.0616
  constraint.torque_q31: 152.967
  constraint.torque_q32: 4.21705
  constraint.torque_q41: 70.1875
  constraint.torque_q42: 1.60352
  constraint.normal_force: 12.9768
  constraint.friction+: 3.94578
  constraint.friction-: 8.83098
  constraint.clearance: -0.0379838
  constraint.corner_previous_front: 0.010946
  constraint.corner_current_front: -3.49952
  constraint.clearance_mid: -3.86619
  constraint.swing_descent: -9.77097
  constraint.impact_friction+: -0.549822
  constraint.impact_friction-: -0.448904
  constraint.liftoff: -0.327266
