format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34274258860427625
  theta_minus: 0.49668534616671922
bezier:
  degree: 5
  coefficients:
    q31: [-0.36793828547725665, -0.71537337078867314, 0.16031607541064569, 0.12701201803288326, 0.41992000542521501, 0.48402008451422923]
    q32: [0.48402008451422923, 0.10607249923734896, 0.13028913952358218, -1.4662386488391652, -0.40818327229775558, -0.36793828547725665]
    q41: [0.040944472328708244, 0.27651320550054531, 4.3815991642269548e-16, 5.6800102919023041e-16, 5.2248034513832843e-15, 0.01588360188772743]
    q42: [0.01588360188772743, 0.2299007106102342, 0.84528298506025379, 1.8, 2.4685034321824861e-20, 0.040944472328708244]
properties:
  dtheta_plus: 0.79595282815199153
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.4061045955501608
  speed: 0.46227002035056791
  max_abs_torque: 46.246482964722375
  min_normal_force_mg: 1.0032205850965301
  max_friction_ratio: 0.43245668140713195
  swing_clearance_mid: 0.071154272877251179
  cost_of_transport: 0.16746054464106847
  torque_cost: 1134.5791378039596
  zero_dynamics_eigenvalue: 0.51419978637329222
  impact_friction_ratio: 0.31302615426214042
  liftoff_velocity: 0.43697036220051849
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1134.58
  max_constraint_violation: 3.61345e-06
  feasible: true
  evaluations: 784
  seconds: 0.202738
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.8367e-06
  constraint.eigenvalue: -0.3858
  constraint.phase_velocity: -0.657582
  constraint.torque_q31: -0.904944
  constraint.torque_q32: -0.959837
  constraint.torque_q41: -0.976578
  constraint.torque_q42: -0.994288
  constraint.normal_force: -0.803382
  constraint.friction+: -0.0729241
  constraint.friction-: -0.386343
  constraint.torso: -0.770765
  constraint.contact_pull: 3.61345e-06
  constraint.reach: -0.4
  constraint.clearance: -1.72864e-07
  constraint.corner_previous_front: -0.048383
  constraint.corner_current_front: -1.00077
  constraint.clearance_mid: -0.423085
  constraint.swing_descent: -5.30252
  constraint.touchdown_forward: -2.47197e-07
  constraint.impact_friction+: -0.775901
  constraint.impact_friction-: -0.178436
  constraint.liftoff: -0.281763
  constraint.speed_min: -0.540954
