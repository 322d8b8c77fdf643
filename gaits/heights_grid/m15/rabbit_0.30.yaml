format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17370049755476957
  theta_minus: 0.20575961135769677
bezier:
  degree: 5
  coefficients:
    q31: [-0.31759059071997187, -0.071236771270497323, 0.0081289271434866819, 0.02120542960551006, 0.063833794941024133, 0.12029998794965568]
    q32: [0.12029998794965568, 0.1042059164270808, -0.33967065337639041, -0.84297261116869637, -0.72716626796683514, -0.31759059071997187]
    q41: [0.26834783988696875, -0.020104209133085416, 1.3824932951905789e-19, 2.9489375825693216e-17, 4.8120416071967263e-17, 0.15148690037264631]
    q42: [0.15148690037264631, 0.36237109241346005, 1.8, 1.8, 1.228764253118954, 0.26834783988696875]
properties:
  dtheta_plus: 0.79842957793341773
  step_length: 0.29999999999999999
  step_duration: 0.77559988439771099
  speed: 0.38679737585696494
  max_abs_torque: 21.098422024341431
  min_normal_force_mg: 0.8282299086362368
  max_friction_ratio: 0.30084042368759817
  swing_clearance_mid: 0.20073888891230135
  cost_of_transport: 0.19425289077950253
  torque_cost: 139.06373079964581
  zero_dynamics_eigenvalue: 0.711088961147744
  impact_friction_ratio: 0.27773110280463492
  liftoff_velocity: 0.44329253463243518
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 139.064
  max_constraint_violation: 3.73551e-07
  feasible: true
  evaluations: 514
  seconds: 0.0809467
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 3.33852e-07
  constraint.eigenvalue: -0.188911
  constraint.phase_velocity: -1.83468
  constraint.torque_q31: -0.994397
  constraint.torque_q32: -0.996967
  constraint.torque_q41: -0.998467
  constraint.torque_q42: -0.980216
  constraint.normal_force: -0.628231
  constraint.friction+: -0.196652
  constraint.friction-: -0.355706
  constraint.torso: -0.941164
  constraint.reach: -0.4
  constraint.clearance: 3.73551e-07
  constraint.clearance_mid: -3.01478
  constraint.swing_descent: -5.59885
  constraint.impact_friction+: -0.749367
  constraint.impact_friction-: -0.214163
  constraint.liftoff: -0.415346
  constraint.speed_min: -0.289323
