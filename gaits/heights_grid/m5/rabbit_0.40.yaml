format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23623336370578402
  theta_minus: 0.2715780208261116
bezier:
  degree: 5
  coefficients:
    q31: [-0.4647658321446374, -0.29003986459264575, -0.14097462339356298, 0.090657849992253306, 0.03542509199692799, 0.15550981932495012]
    q32: [0.15550981932495012, 0.18522422818462736, 0.14340080885956089, -0.72392286693943342, -0.80997586418165457, -0.4647658321446374]
    q41: [0.27506262658131736, 0.12443727201533025, 1.5589456105758186e-17, 0, 0, 0.050134092705933463]
    q42: [0.050134092705933463, 0.15743544317839409, 0.43238063224811535, 1.8, 1.1277202906144943, 0.27506262658131736]
properties:
  dtheta_plus: 0.93361503519228117
  step_length: 0.40000000000000002
  step_duration: 0.86863384459095516
  speed: 0.46049322449364427
  max_abs_torque: 18.990647309047155
  min_normal_force_mg: 0.80772930381818953
  max_friction_ratio: 0.37130310123639854
  swing_clearance_mid: 0.10046165492019332
  cost_of_transport: 0.13010966062903218
  torque_cost: 168.34844971493402
  zero_dynamics_eigenvalue: 0.66826287080364855
  impact_friction_ratio: 0.38631707858817421
  liftoff_velocity: 0.42514696274077013
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 168.348
  max_constraint_violation: 2.8258e-06
  feasible: true
  evaluations: 839
  seconds: 0.209314
  nlopt_status: 3
  settings.step_length: 0.4
  settings.speed: free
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
  constraint.periodicity: -2.8258e-06
  constraint.eigenvalue: -0.231737
  constraint.phase_velocity: -2.88106
  constraint.torque_q31: -0.983971
  constraint.torque_q32: -0.988197
  constraint.torque_q41: -0.994732
  constraint.torque_q42: -0.995632
  constraint.normal_force: -0.607728
  constraint.friction+: -0.103952
  constraint.friction-: -0.300571
  constraint.torso: -0.836794
  constraint.clearance: -4.25034e-07
  constraint.clearance_mid: -1.00923
  constraint.swing_descent: -3.3918
  constraint.impact_friction+: -0.826768
  constraint.impact_friction-: -0.106045
  constraint.liftoff: -0.335825
  constraint.speed_min: -0.534997
