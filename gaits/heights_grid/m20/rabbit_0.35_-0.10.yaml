format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11080774632195739
  theta_minus: 0.36053002039844817
bezier:
  degree: 5
  coefficients:
    q31: [-0.082598999199046494, 0.094784777215616331, -0.052756384650849725, 0.20335164632095776, 0.10663894237057214, 0.056453617679490017]
    q32: [0.056453617679490017, -0.10505305021862689, -0.7687953468583536, -0.64346844001096937, -0.33925339832085966, -0.082598999199046494]
    q41: [0.1036111269899538, -0.07933169949824305, 0, 0, 0.4427627130521633, 0.76818142667369194]
    q42: [0.76818142667369194, 1.2185222972508694, 1.8, 1.8, 0.88656537221317477, 0.1036111269899538]
properties:
  dtheta_plus: 0.73084684819440615
  step_length: 0.35000000000000009
  step_height: -0.10000000000000001
  step_duration: 0.60829653413135498
  speed: 0.57537727138261385
  max_abs_torque: 22.007330225329071
  min_normal_force_mg: 0.19994024417124764
  max_friction_ratio: 0.25061126573260356
  swing_clearance_mid: 0.21872161975183896
  cost_of_transport: 0.23316358211298821
  torque_cost: 143.30967129726582
  zero_dynamics_eigenvalue: 0.3592122001710743
  impact_friction_ratio: 0.16816150675264757
  liftoff_velocity: 0.72953776541135007
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 143.308
  max_constraint_violation: 9.50972e-06
  feasible: true
  evaluations: 935
  seconds: 0.149577
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -9.50972e-06
  constraint.eigenvalue: -0.540788
  constraint.phase_velocity: -5.61339
  constraint.torque_q31: -0.998845
  constraint.torque_q32: -0.99289
  constraint.torque_q41: -0.978475
  constraint.torque_q42: -0.994128
  constraint.normal_force: 4.73816e-06
  constraint.friction+: -0.0654476
  constraint.friction-: -0.134548
  constraint.torso: -0.866643
  constraint.reach: -0.4
  constraint.clearance: -4.08054e-07
  constraint.corner_previous_front: -0.211766
  constraint.corner_current_front: -3.17847
  constraint.clearance_mid: -3.37443
  constraint.swing_descent: -6.73324
  constraint.impact_friction+: -0.65891
  constraint.impact_friction-: -0.327244
  constraint.liftoff: -0.443162
  constraint.speed_min: -0.91794
