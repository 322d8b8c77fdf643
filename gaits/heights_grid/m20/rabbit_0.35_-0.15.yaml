format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.091177437313265053
  theta_minus: 0.4056564886127631
bezier:
  degree: 5
  coefficients:
    q31: [-0.04662513170453654, 0.15336957631497722, -0.10534263711167641, 0.1967407534375635, 0.062844502557894699, 0.0041812494532490058]
    q32: [0.0041812494532490058, -0.13964257795682006, -0.93602309538197004, -0.51858539863939235, -0.3069528014077389, -0.04662513170453654]
    q41: [0.10517927640297343, -0.13466837015626393, 0, 0.21525199087914457, 0.67644054287646793, 0.99723436593945869]
    q42: [0.99723436593945869, 1.4023630746561397, 1.8, 1.8, 0.96634419209041589, 0.10517927640297343]
properties:
  dtheta_plus: 0.65116945785858182
  step_length: 0.35000000000000003
  step_height: -0.14999999999999999
  step_duration: 0.64074078315953376
  speed: 0.54624273840370774
  max_abs_torque: 16.841993197861306
  min_normal_force_mg: 0.19950570620234326
  max_friction_ratio: 0.22788911761811756
  swing_clearance_mid: 0.22631522368227955
  cost_of_transport: 0.33379090826352009
  torque_cost: 246.56429099015227
  zero_dynamics_eigenvalue: 0.27415452493645087
  impact_friction_ratio: 0.13838631335959514
  liftoff_velocity: 0.68868873407918718
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 246.564
  max_constraint_violation: 6.18582e-06
  feasible: true
  evaluations: 714
  seconds: 0.115498
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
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
  constraint.periodicity: -1.37778e-06
  constraint.eigenvalue: -0.625845
  constraint.phase_velocity: -4.2264
  constraint.torque_q31: -0.996196
  constraint.torque_q32: -0.991459
  constraint.torque_q41: -0.991493
  constraint.torque_q42: -0.987393
  constraint.normal_force: 6.18582e-06
  constraint.friction+: -0.092725
  constraint.friction-: -0.0820434
  constraint.torso: -0.838097
  constraint.reach: -0.4
  constraint.clearance: -1.0339e-06
  constraint.corner_previous_front: -0.125443
  constraint.corner_current_front: -3.52548
  constraint.clearance_mid: -3.5263
  constraint.swing_descent: -7.99783
  constraint.impact_friction+: -0.63236
  constraint.impact_friction-: -0.3582
  constraint.liftoff: -0.370676
  constraint.speed_min: -0.820811
