format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37496287245610749
  theta_minus: 0.39752232009255606
bezier:
  degree: 5
  coefficients:
    q31: [-0.86016757278760558, -0.99526012186327428, -0.075053695997496742, 0.060551492590801642, -0.1874302216129658, 0.039162829119736675]
    q32: [0.039162829119736675, -0.1461990533808839, 0.92667473170754211, -0.77461494647535689, -1.3669801704881615, -0.86016757278760558]
    q41: [0.27105934444555629, 0.42733975292568382, 1.3966828958004484e-16, 0, 3.7376797842714702e-16, 0.017368925728198828]
    q42: [0.017368925728198828, 0.22279759010399802, 2.2840681834164486e-20, 1.8, 1.3923897058578329, 0.27105934444555629]
properties:
  dtheta_plus: 0.89774999529652888
  step_length: 0.60000000000000009
  step_duration: 1.2471294244048692
  speed: 0.48110483824589451
  max_abs_torque: 59.280150784211408
  min_normal_force_mg: 0.62416522632110394
  max_friction_ratio: 0.59999994623455244
  swing_clearance_mid: 0.12016602755837857
  cost_of_transport: 0.23621927863461739
  torque_cost: 1294.9374435930456
  zero_dynamics_eigenvalue: 0.48037537518684453
  impact_friction_ratio: 0.43142567364149015
  liftoff_velocity: 0.45056276931159966
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.21 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1294.93
  max_constraint_violation: 2.33321e-06
  feasible: true
  evaluations: 478
  seconds: 0.227166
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
  constraint.periodicity: -2.33321e-06
  constraint.eigenvalue: -0.419625
  constraint.phase_velocity: -1.51298
  constraint.torque_q31: -0.863108
  constraint.torque_q32: -0.843815
  constraint.torque_q41: -0.987031
  constraint.torque_q42: -0.992092
  constraint.normal_force: -0.424164
  constraint.friction+: 4.24348e-07
  constraint.friction-: -0.607503
  constraint.clearance: -0.125646
  constraint.clearance_mid: -1.40332
  constraint.swing_descent: -3.22087
  constraint.impact_friction+: -0.947048
  constraint.impact_friction-: -0.154784
  constraint.liftoff: -0.24637
