format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33947038183453693
  theta_minus: 0.36589622514604142
bezier:
  degree: 5
  coefficients:
    q31: [-0.66561553769974813, -0.67240344682745357, -0.039857747273049603, -0.0073720451010179612, -0.036868591687227607, 0.16738279156444916]
    q32: [0.16738279156444916, 0.10045652580192059, 0.82479050695065703, -0.90149947316887158, -1.1101274142576329, -0.66561553769974813]
    q41: [0.27955771290371634, 0.39315867425533435, 0, 2.5683563620055444e-16, 0, 0.024294268336478537]
    q42: [0.024294268336478537, 0.21924470526550974, 2.5475362921620337e-17, 1.8, 1.2629518500275483, 0.27955771290371634]
properties:
  dtheta_plus: 0.87183955533669166
  step_length: 0.54999999999999993
  step_duration: 1.1757239022393187
  speed: 0.46779690278683084
  max_abs_torque: 44.967427925824843
  min_normal_force_mg: 0.53639595408635099
  max_friction_ratio: 0.59995874193774001
  swing_clearance_mid: 0.10130618703052929
  cost_of_transport: 0.20217255958581401
  torque_cost: 891.96834391483299
  zero_dynamics_eigenvalue: 0.52836569173907599
  impact_friction_ratio: 0.4117469771644125
  liftoff_velocity: 0.41365858124711907
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.42 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 891.962
  max_constraint_violation: 5.37061e-06
  feasible: true
  evaluations: 496
  seconds: 0.250746
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -5.37061e-06
  constraint.eigenvalue: -0.371634
  constraint.phase_velocity: -1.57499
  constraint.torque_q31: -0.910364
  constraint.torque_q32: -0.942244
  constraint.torque_q41: -0.986737
  constraint.torque_q42: -0.99103
  constraint.normal_force: -0.336392
  constraint.friction+: -2.04788e-05
  constraint.friction-: -0.582485
  constraint.clearance: -0.0982526
  constraint.clearance_mid: -1.02612
  constraint.swing_descent: -3.24218
  constraint.impact_friction+: -0.935546
  constraint.impact_friction-: -0.174075
  constraint.liftoff: -0.236105
