format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37056632083918251
  theta_minus: 0.40360268603377997
bezier:
  degree: 5
  coefficients:
    q31: [-0.98173795009135001, -1.1388284102996911, -0.43225725253972846, 0.087574445261427977, -0.21282936651153714, -0.052866252815701398]
    q32: [-0.052866252815701398, -0.20094586852786836, 0.35202337541217354, -0.70933557394849089, -1.341786041242317, -0.98173795009135001]
    q41: [0.32804140273009086, 0.55811852574417065, 2.1740039955598724e-16, 0, 2.030728824752762e-16, 0.018636021924718599]
    q42: [0.018636021924718599, 0.18401391712516077, 2.6853178221178506e-16, 1.8, 1.3024616479806237, 0.32804140273009086]
properties:
  dtheta_plus: 0.9702772275228847
  step_length: 0.59999999999999998
  step_duration: 1.076569482621857
  speed: 0.55732584815498509
  max_abs_torque: 43.62095146832641
  min_normal_force_mg: 0.51841781330863523
  max_friction_ratio: 0.59999981821458848
  swing_clearance_mid: 0.10423055875453063
  cost_of_transport: 0.17489871773359714
  torque_cost: 736.24525609015791
  zero_dynamics_eigenvalue: 0.46210054958377078
  impact_friction_ratio: 0.46340437034413623
  liftoff_velocity: 0.45199136590978845
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.21 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 736.243
  max_constraint_violation: 2.23241e-06
  feasible: true
  evaluations: 665
  seconds: 0.327559
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.23241e-06
  constraint.eigenvalue: -0.437899
  constraint.phase_velocity: -3.95639
  constraint.torque_q31: -0.92787
  constraint.torque_q32: -0.915431
  constraint.torque_q41: -0.991049
  constraint.torque_q42: -0.997908
  constraint.normal_force: -0.318417
  constraint.friction+: 1.42416e-07
  constraint.friction-: -0.423885
  constraint.clearance: -0.1177
  constraint.clearance_mid: -1.08461
  constraint.swing_descent: -3.36317
  constraint.impact_friction+: -0.964842
  constraint.impact_friction-: -0.123935
  constraint.liftoff: -0.260135
