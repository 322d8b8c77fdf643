format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31071234300340156
  theta_minus: 0.32537017918795297
bezier:
  degree: 5
  coefficients:
    q31: [-0.66238475558586318, -0.61541241388347434, -0.17601218191598209, -0.082270645593104222, -0.12498908274531276, 0.057709316016081119]
    q32: [0.057709316016081119, 0.060386335756233304, 0.57440016271111716, -0.83733688199421374, -1.0512354198483118, -0.66238475558586318]
    q41: [0.20317435930750477, 0.31166542206705361, 1.277401050289057e-16, 1.4089632448110282e-20, 0.068184405830558487, 0.049210362626207552]
    q42: [0.049210362626207552, 0.19687251739343681, 2.4862059069454038e-17, 1.2972740785555603, 1.0148402538144701, 0.20317435930750477]
properties:
  dtheta_plus: 1.1090135571717239
  step_length: 0.41166666666666657
  step_duration: 0.90600292337802879
  speed: 0.45437675314751613
  max_abs_torque: 23.951090987735771
  min_normal_force_mg: 0.58312110064031764
  max_friction_ratio: 0.51429016196029897
  swing_clearance_mid: 0.050224184963303331
  cost_of_transport: 0.097400319243716046
  torque_cost: 221.90994137146276
  zero_dynamics_eigenvalue: 0.58092327089765761
  impact_friction_ratio: 0.33039390836730992
  liftoff_velocity: 0.39423477927503298
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 221.908
  max_constraint_violation: 3.80644e-06
  feasible: true
  evaluations: 465
  seconds: 0.155833
  nlopt_status: 3
  settings.step_length: 0.411667
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.80644e-06
  constraint.eigenvalue: -0.319077
  constraint.phase_velocity: -3.33109
  constraint.torque_q31: -0.974504
  constraint.torque_q32: -0.986385
  constraint.torque_q41: -0.994048
  constraint.torque_q42: -0.999455
  constraint.normal_force: -0.383119
  constraint.friction+: -0.0499783
  constraint.friction-: -0.381939
  constraint.clearance: 1.02348e-06
  constraint.clearance_mid: -0.22498
  constraint.swing_descent: -2.10416
  constraint.impact_friction+: -0.883425
  constraint.impact_friction-: -0.255996
  constraint.liftoff: -0.228859
