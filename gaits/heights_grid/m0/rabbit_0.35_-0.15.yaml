format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095943288889523817
  theta_minus: 0.40180000500229607
bezier:
  degree: 5
  coefficients:
    q31: [-0.034294547098777051, 0.18132123856047022, 0.074001839041531667, 0.21030834925443051, 0.086205646795616014, 0.03529578899178315]
    q32: [0.03529578899178315, -0.054302083316217303, -0.6149685772643444, -0.47427520332748463, -0.26374792603883324, -0.034294547098777051]
    q41: [0.15646601105358457, -0.097541337196126982, 1.5660679665221452e-18, 0.30498032498955691, 0.71918176032470194, 1.0127719266561039]
    q42: [1.0127719266561039, 1.3278301693525265, 1.8, 1.8, 0.93862826194485471, 0.15646601105358457]
properties:
  dtheta_plus: 0.71326638816266708
  step_length: 0.34999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.6196928299927813
  speed: 0.56479594899311159
  max_abs_torque: 13.236172747402819
  min_normal_force_mg: 0.19934163418715076
  max_friction_ratio: 0.22469212673375347
  swing_clearance_mid: 0.22634654919438763
  cost_of_transport: 0.26175204768237831
  torque_cost: 170.26546729951079
  zero_dynamics_eigenvalue: 0.26907494908161633
  impact_friction_ratio: 0.17668850886709761
  liftoff_velocity: 0.6688078400557117
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 170.266
  max_constraint_violation: 1.5045e-06
  feasible: true
  evaluations: 841
  seconds: 0.136953
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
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
  constraint.periodicity: 4.35927e-07
  constraint.eigenvalue: -0.630925
  constraint.phase_velocity: -5.7356
  constraint.torque_q31: -0.997697
  constraint.torque_q32: -0.992491
  constraint.torque_q41: -0.994671
  constraint.torque_q42: -0.992214
  constraint.normal_force: 1.5045e-06
  constraint.friction+: -0.0720388
  constraint.friction-: -0.110981
  constraint.torso: -0.764659
  constraint.reach: -0.4
  constraint.clearance: -1.23229e-09
  constraint.corner_previous_front: -0.167737
  constraint.corner_current_front: -3.14755
  constraint.clearance_mid: -3.52693
  constraint.swing_descent: -8.23457
  constraint.impact_friction+: -0.666367
  constraint.impact_friction-: -0.31838
  constraint.liftoff: -0.352969
  constraint.speed_min: -0.882653
