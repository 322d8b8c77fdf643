format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27087936241813199
  theta_minus: 0.3020416696032569
bezier:
  degree: 5
  coefficients:
    q31: [-0.51415047156560023, -0.36830996352607137, -0.092281042698163618, 0.036295927093199891, 0.017726319189085467, 0.17620474189373636]
    q32: [0.17620474189373636, 0.20105815665851018, 0.45971184726284886, -0.82659658087060783, -0.9042330053023333, -0.51415047156560023]
    q41: [0.27328080860757958, 0.19404683165616377, 1.4371939106173302e-19, 8.197048966984103e-17, 9.0974808078277607e-18, 0.038412445731684217]
    q42: [0.038412445731684217, 0.16620021010412761, 6.3785240822522676e-17, 1.8, 1.1548008524064661, 0.27328080860757958]
properties:
  dtheta_plus: 0.93899954941486308
  step_length: 0.44999999999999996
  step_duration: 0.98677890611769292
  speed: 0.45602920493147281
  max_abs_torque: 27.115111543533416
  min_normal_force_mg: 0.721741287138148
  max_friction_ratio: 0.45890050185847453
  swing_clearance_mid: 0.07954550947901784
  cost_of_transport: 0.15753530757271361
  torque_cost: 319.6869120127688
  zero_dynamics_eigenvalue: 0.6231471295400699
  impact_friction_ratio: 0.37339125605005219
  liftoff_velocity: 0.43024322954824268
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.42 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 319.684
  max_constraint_violation: 4.94548e-06
  feasible: true
  evaluations: 582
  seconds: 0.480408
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -4.94548e-06
  constraint.eigenvalue: -0.276853
  constraint.phase_velocity: -2.15517
  constraint.torque_q31: -0.967323
  constraint.torque_q32: -0.976243
  constraint.torque_q41: -0.99016
  constraint.torque_q42: -0.993277
  constraint.normal_force: -0.521738
  constraint.friction+: -0.101835
  constraint.friction-: -0.487339
  constraint.clearance: -0.0257298
  constraint.clearance_mid: -0.59091
  constraint.swing_descent: -3.33704
  constraint.impact_friction+: -0.911896
  constraint.impact_friction-: -0.212292
  constraint.liftoff: -0.29452
