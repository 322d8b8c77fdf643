format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33910222929919265
  theta_minus: 0.36637973051353961
bezier:
  degree: 5
  coefficients:
    q31: [-0.62219949188706813, -0.60622977866262073, -0.011305041289831248, -0.065369520726141314, 0.014407291198020148, 0.21272981841213334]
    q32: [0.21272981841213334, 0.18958335330645082, 0.90509479505172674, -1.0278332493309492, -1.0557840922440898, -0.62219949188706813]
    q41: [0.2840814034859423, 0.44174275181103523, 7.4011066758957615e-21, 1.1234807255863457e-16, 3.6678273007683926e-16, 0.025186702513003832]
    q42: [0.025186702513003832, 0.22678569874884269, 1.0655655110030855e-18, 1.8, 1.2389609388668299, 0.2840814034859423]
properties:
  dtheta_plus: 0.8839011897491057
  step_length: 0.55000000000000004
  step_duration: 1.1857662535713267
  speed: 0.46383509257705169
  max_abs_torque: 49.155716907055769
  min_normal_force_mg: 0.53729059266083024
  max_friction_ratio: 0.59999749479266284
  swing_clearance_mid: 0.09949034383979144
  cost_of_transport: 0.21362775057275271
  torque_cost: 1002.0484588802076
  zero_dynamics_eigenvalue: 0.52704091030572753
  impact_friction_ratio: 0.40366131814173933
  liftoff_velocity: 0.4085594403040208
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.63 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1002.04
  max_constraint_violation: 9.64864e-06
  feasible: true
  evaluations: 428
  seconds: 0.183886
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
  constraint.periodicity: -9.64864e-06
  constraint.eigenvalue: -0.372959
  constraint.phase_velocity: -1.39895
  constraint.torque_q31: -0.894316
  constraint.torque_q32: -0.959427
  constraint.torque_q41: -0.987013
  constraint.torque_q42: -0.991592
  constraint.normal_force: -0.337283
  constraint.friction+: 1.83358e-06
  constraint.friction-: -0.609413
  constraint.clearance: -0.103815
  constraint.clearance_mid: -0.989807
  constraint.swing_descent: -3.36566
  constraint.impact_friction+: -0.930696
  constraint.impact_friction-: -0.182065
  constraint.liftoff: -0.225015
