format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37559321266214818
  theta_minus: 0.39681340575422702
bezier:
  degree: 5
  coefficients:
    q31: [-0.85900933010332758, -1.0204968313105742, -0.24184946747291136, 0.14467073101975564, -0.20737434164554897, 0.025858457341123797]
    q32: [0.025858457341123797, -0.090498249738864861, 0.30468306469229067, -0.23601075355935719, -1.2723562702352011, -0.85900933010332758]
    q41: [0.26545687460452388, 0.48842016809403177, 2.4616895029578104e-21, 0, 0.074974413805244333, 0.040534536548371497]
    q42: [0.040534536548371497, 0.12526848491300821, 1.0651108464105477, 1.1094514025701983, 1.2839923223143943, 0.26545687460452388]
properties:
  dtheta_plus: 0.90459949511360938
  step_length: 0.59999999999999987
  step_duration: 1.189354544583364
  speed: 0.50447530783193206
  max_abs_torque: 74.46286479247199
  min_normal_force_mg: 0.48697314749162512
  max_friction_ratio: 0.49999998623868658
  swing_clearance_mid: 0.15095343573647754
  cost_of_transport: 0.20143028313892683
  torque_cost: 1172.3830987887586
  zero_dynamics_eigenvalue: 0.49416541512882295
  impact_friction_ratio: 0.4721511021438361
  liftoff_velocity: 0.43875998098826374
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1172.38
  max_constraint_violation: 1.17086e-06
  feasible: true
  evaluations: 2516
  seconds: 0.410198
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -1.17086e-06
  constraint.eigenvalue: -0.405835
  constraint.phase_velocity: -2.4845
  constraint.torque_q31: -0.886941
  constraint.torque_q32: -0.753567
  constraint.torque_q41: -0.99583
  constraint.torque_q42: -0.990037
  constraint.normal_force: -0.286972
  constraint.friction+: 6.71641e-08
  constraint.friction-: -0.381412
  constraint.torso: -0.330584
  constraint.reach: -0.4
  constraint.clearance: -0.044905
  constraint.clearance_mid: -2.01907
  constraint.swing_descent: -2.3567
  constraint.impact_friction+: -0.87909
  constraint.impact_friction-: -0.025183
  constraint.liftoff: -0.244576
  constraint.speed_min: -0.681595
