format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17425041355973311
  theta_minus: 0.20098386737657742
bezier:
  degree: 5
  coefficients:
    q31: [-0.31991399443942375, -0.058513979485439072, 0.029953494275786762, 0.016884622114355336, 0.079884127331336832, 0.11288934972065967]
    q32: [0.11288934972065967, 0.067180141520843145, -0.31266475345233158, -0.94353691983893317, -0.83023750452848932, -0.31991399443942375]
    q41: [0.2462154614023456, -0.060360565849907261, 2.1125331789983578e-16, 0.0065600461041397844, 1.4822031144716248e-15, 0.14075635107651188]
    q42: [0.14075635107651188, 0.36966917364163521, 1.8, 1.7999999999999998, 1.4528801400064077, 0.2462154614023456]
properties:
  dtheta_plus: 0.89520466853922154
  step_length: 0.24499999999999997
  step_duration: 0.64690351509965183
  speed: 0.37872726655729966
  max_abs_torque: 15.305837437662946
  min_normal_force_mg: 0.66368578342072582
  max_friction_ratio: 0.28044380444263822
  swing_clearance_mid: 0.17647815051730167
  cost_of_transport: 0.15857993168734097
  torque_cost: 63.878093406054596
  zero_dynamics_eigenvalue: 0.71472559864600971
  impact_friction_ratio: 0.20870244210480215
  liftoff_velocity: 0.40249136518331996
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 63.8781
  max_constraint_violation: 3.40091e-07
  feasible: true
  evaluations: 574
  seconds: 0.184877
  nlopt_status: 3
  settings.step_length: 0.245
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
  constraint.periodicity: 3.34059e-07
  constraint.eigenvalue: -0.185274
  constraint.phase_velocity: -3.26515
  constraint.torque_q31: -0.997272
  constraint.torque_q32: -0.998166
  constraint.torque_q41: -0.999626
  constraint.torque_q42: -0.989588
  constraint.normal_force: -0.463686
  constraint.friction+: -0.305611
  constraint.friction-: -0.356182
  constraint.clearance: 3.40091e-07
  constraint.clearance_mid: -3.30435
  constraint.swing_descent: -5.49347
  constraint.impact_friction+: -0.791645
  constraint.impact_friction-: -0.383044
  constraint.liftoff: -0.344185
