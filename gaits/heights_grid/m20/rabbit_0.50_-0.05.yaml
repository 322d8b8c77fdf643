format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22081780259210101
  theta_minus: 0.42005013898700183
bezier:
  degree: 5
  coefficients:
    q31: [-0.25444268531982916, 0.0060352320425465233, 0.057227210307947876, 0.05409256711631058, 0.24491412498300319, 0.38597043292858324]
    q32: [0.38597043292858324, 0.36658614852357452, -0.17409659073086955, -0.91280216338015518, -0.6905306226463882, -0.25444268531982916]
    q41: [0.15243160979878106, -0.047532451935537318, 0, 0, 0, 0.15334125646016189]
    q42: [0.15334125646016189, 0.45944558472115954, 1.8, 1.8, 1.1957860101810101, 0.15243160979878106]
properties:
  dtheta_plus: 1.1823018848406419
  step_length: 0.5
  step_height: -0.050000000000000003
  step_duration: 0.70270353441685507
  speed: 0.71153761936736171
  max_abs_torque: 23.026723547824652
  min_normal_force_mg: 0.62814135497343315
  max_friction_ratio: 0.50001314297311916
  swing_clearance_mid: 0.21569110797389629
  cost_of_transport: 0.15771783744030024
  torque_cost: 89.115537463796386
  zero_dynamics_eigenvalue: 0.50639915028820115
  impact_friction_ratio: 0.32151642901777144
  liftoff_velocity: 0.64445590727329494
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.1156
  max_constraint_violation: 8.1893e-06
  feasible: true
  evaluations: 783
  seconds: 0.123073
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: 5.46243e-07
  constraint.eigenvalue: -0.393601
  constraint.phase_velocity: -9.2251
  constraint.torque_q31: -0.998118
  constraint.torque_q32: -0.995947
  constraint.torque_q41: -0.999105
  constraint.torque_q42: -0.976434
  constraint.normal_force: -0.428142
  constraint.friction+: 8.1893e-06
  constraint.friction-: -0.37754
  constraint.torso: -0.916441
  constraint.reach: -0.4
  constraint.clearance: 9.89225e-07
  constraint.corner_previous_front: -0.575015
  constraint.corner_current_front: -3.2228
  constraint.clearance_mid: -3.31382
  constraint.swing_descent: -2.61921
  constraint.impact_friction+: -0.782087
  constraint.impact_friction-: -0.169917
  constraint.liftoff: -0.33135
  constraint.speed_min: -1.37179
