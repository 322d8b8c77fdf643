format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51542382796542197
  theta_minus: 0.15945208188228144
bezier:
  degree: 5
  coefficients:
    q31: [-1.7154237016111229, -4.2680879983188209, -0.11052576885125739, -1.4302794924852467, 1.1759870884692454, -0.63809938196137594]
    q32: [-0.63809938196137594, -3.3159349036086301, 1.4999999927840344, -1.4999999984853847, -1.5, -1.7154237016111229]
    q41: [1.2, 1.4662520333523961, 0, 5.8333094056184126e-08, 0, 0.3951031803959128]
    q42: [0.3951031803959128, 0.90874743702137306, 1.8, 1.8, 1.7999999924329781, 1.2]
properties:
  dtheta_plus: 0.13687785646852166
  step_length: 0.44999999999999968
  step_height: 0.20000000000000001
  step_duration: 634383.7678310062
  speed: 7.0934980183773459e-07
  max_abs_torque: 261.57370709760943
  min_normal_force_mg: 0.034868557627747189
  max_friction_ratio: 26.586261992706479
  swing_clearance_mid: 0.35075733589173119
  cost_of_transport: 2.7371225765942948
  torque_cost: 19990226851.724911
  zero_dynamics_eigenvalue: 0.35836899853659077
  impact_friction_ratio: 0.34436808768202987
  liftoff_velocity: 0.048723452991468845
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.75915e+10
  max_constraint_violation: 373.655
  feasible: false
  evaluations: 719
  seconds: 0.123854
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -0.487923
  constraint.eigenvalue: -0.541631
  constraint.phase_velocity: 373.655
  constraint.torque_q31: 1.74831
  constraint.torque_q32: -0.115917
  constraint.torque_q41: -0.316835
  constraint.torque_q42: -0.960188
  constraint.normal_force: 0.165131
  constraint.friction+: -0.420906
  constraint.friction-: 0.90959
  constraint.clearance: 0.102648
  constraint.corner_current_back: -4.88925
  constraint.corner_target_near: -3.04032
  constraint.clearance_mid: -6.01515
  constraint.swing_descent: -41.0542
  constraint.impact_friction+: -0.147151
  constraint.impact_friction-: -0.798356
  constraint.liftoff: -0.255959
