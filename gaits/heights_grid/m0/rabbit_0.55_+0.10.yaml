format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39513994959167731
  theta_minus: 0.35992467954465246
bezier:
  degree: 5
  coefficients:
    q31: [-1.2274041422731365, -1.9117386910365388, -0.66308071978833205, 0.73887755930846055, 0.31836896119366159, -0.054955360031856026]
    q32: [-0.054955360031856026, -0.70937811231174797, 0.49724689355197704, -1.4895658626373507, -1.5, -1.2274041422731365]
    q41: [1.0122085026738279, 1.3414193972156681, 8.435257014570755e-20, 7.8376183753545416e-05, 1.236800451889287e-20, 0.17744019646392653]
    q42: [0.17744019646392653, 0.45085157040992019, 1.8, 1.3116710738186836, 1.8, 1.0122085026738279]
properties:
  dtheta_plus: 0.685476538609055
  step_length: 0.54999999999999982
  step_height: 0.10000000000000001
  step_duration: 1.2853859077236516
  speed: 0.42788706231735485
  max_abs_torque: 87.675310312172968
  min_normal_force_mg: 0.64033234235738834
  max_friction_ratio: 0.39760582245098708
  swing_clearance_mid: 0.17578478126029684
  cost_of_transport: 0.51798025776839962
  torque_cost: 3925.5440712216036
  zero_dynamics_eigenvalue: 0.39286176349045021
  impact_friction_ratio: 0.087362055645022599
  liftoff_velocity: 0.1533021767086386
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3925.54
  max_constraint_violation: 3.51906e-06
  feasible: true
  evaluations: 5202
  seconds: 0.853892
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -3.51906e-06
  constraint.eigenvalue: -0.507138
  constraint.phase_velocity: -1.96833
  constraint.torque_q31: -0.852331
  constraint.torque_q32: -0.862329
  constraint.torque_q41: -0.658355
  constraint.torque_q42: -0.979248
  constraint.normal_force: -0.440332
  constraint.friction+: -0.145784
  constraint.friction-: -0.141002
  constraint.torso: -7.10876e-13
  constraint.reach: 3.4639e-13
  constraint.clearance: 8.24341e-14
  constraint.corner_current_back: -3.19715
  constraint.corner_target_near: -3.39569
  constraint.clearance_mid: -2.5157
  constraint.swing_descent: -17.1386
  constraint.impact_friction+: -0.411072
  constraint.impact_friction-: -0.585133
  constraint.liftoff: -0.160783
  constraint.speed_min: -0.426356
