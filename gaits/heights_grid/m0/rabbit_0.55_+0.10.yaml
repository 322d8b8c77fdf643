format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40358947568062109
  theta_minus: 0.34987627796046383
bezier:
  degree: 5
  coefficients:
    q31: [-1.1478000623531994, -1.906304163625651, -0.93692747083516437, 1.3756662991302973, 0.43161861924928296, 0.0069705713653268053]
    q32: [0.0069705713653268053, -0.75403703030523928, 0.017751201128169625, -1.5, -1.5, -1.1478000623531994]
    q41: [0.98412832723424115, 1.2766000947947014, 0, 0, 0, 0.18151856707935857]
    q42: [0.18151856707935857, 0.47061561261392904, 1.8, 1.5561800590491717, 1.8, 0.98412832723424115]
properties:
  dtheta_plus: 0.6444703291957351
  step_length: 0.54999999999999993
  step_height: 0.10000000000000001
  step_duration: 1.3517626323197156
  speed: 0.40687616808593308
  max_abs_torque: 75.370478876559872
  min_normal_force_mg: 0.63026335942567846
  max_friction_ratio: 0.38427930735367616
  swing_clearance_mid: 0.19919090333608019
  cost_of_transport: 0.53139362770327314
  torque_cost: 3599.9692543848209
  zero_dynamics_eigenvalue: 0.4036863520930733
  impact_friction_ratio: 0.13422887395228927
  liftoff_velocity: 0.17428595540866526
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3599.94
  max_constraint_violation: 9.33972e-06
  feasible: true
  evaluations: 8248
  seconds: 2.02642
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -9.33972e-06
  constraint.eigenvalue: -0.496314
  constraint.phase_velocity: -3.81839
  constraint.torque_q31: -0.865264
  constraint.torque_q32: -0.913334
  constraint.torque_q41: -0.747521
  constraint.torque_q42: -0.986781
  constraint.normal_force: -0.430262
  constraint.friction+: -0.109885
  constraint.friction-: -0.146901
  constraint.torso: 7.83191e-06
  constraint.clearance: -8.78449e-07
  constraint.corner_current_back: -3.16845
  constraint.corner_target_near: -5.2789
  constraint.clearance_mid: -2.98382
  constraint.swing_descent: -19.4309
  constraint.impact_friction+: -0.36252
  constraint.impact_friction-: -0.628591
  constraint.liftoff: -0.189952
  constraint.speed_min: -0.356668
