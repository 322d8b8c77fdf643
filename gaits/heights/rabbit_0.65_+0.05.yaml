format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43855479321044177
  theta_minus: 0.42822372787328816
bezier:
  degree: 5
  coefficients:
    q31: [-1.3309935521786365, -2.1363617192358779, -0.77239649541815825, 0.86564617319825243, 0.045550534824108375, -0.11950189838407077]
    q32: [-0.11950189838407077, -0.72151927989901554, -0.63934209143173859, -0.62241055410647739, -1.5, -1.3309935521786365]
    q41: [0.72151428499211601, 1.2637529349078147, 0, 0, 2.7105054312137611e-20, 0.032088019570444361]
    q42: [0.032088019570444361, 0.19105437994291791, 1.7999740956893782, 1.8, 1.7945058673782255, 0.72151428499211601]
properties:
  dtheta_plus: 0.76526821885115137
  step_length: 0.65000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.2817067010924101
  speed: 0.50713630462101755
  max_abs_torque: 60.089344199140811
  min_normal_force_mg: 0.52960848732786281
  max_friction_ratio: 0.59999898533301299
  swing_clearance_mid: 0.20723050841503116
  cost_of_transport: 0.33995319393778134
  torque_cost: 1963.3666739760106
  zero_dynamics_eigenvalue: 0.35770805371893732
  impact_friction_ratio: 0.34187119220562134
  liftoff_velocity: 0.21271074778175153
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1963.35
  max_constraint_violation: 9.11427e-06
  feasible: true
  evaluations: 5432
  seconds: 0.846946
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -9.11427e-06
  constraint.eigenvalue: -0.542292
  constraint.phase_velocity: -4.10522
  constraint.torque_q31: -0.839896
  constraint.torque_q32: -0.991176
  constraint.torque_q41: -0.949329
  constraint.torque_q42: -0.98771
  constraint.normal_force: -0.329607
  constraint.friction+: 2.24568e-07
  constraint.friction-: -0.378656
  constraint.clearance: -6.1916e-07
  constraint.corner_current_back: -3.9681
  constraint.corner_target_near: -0.0282137
  constraint.clearance_mid: -3.14461
  constraint.swing_descent: -9.41725
  constraint.impact_friction+: -0.891228
  constraint.impact_friction-: -0.24425
  constraint.liftoff: -0.159893
