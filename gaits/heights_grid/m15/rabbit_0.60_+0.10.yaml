format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4373422287164403
  theta_minus: 0.38472491012642118
bezier:
  degree: 5
  coefficients:
    q31: [-1.3136578198844235, -1.9861582671276441, -0.48259372688862057, 0.27874719876828158, 0.15472475481371123, -0.030660239564550329]
    q32: [-0.030660239564550329, -0.47226819499899608, 1.3194695333779782, -1.4088080246179924, -1.5, -1.3136578198844235]
    q41: [0.96888302505515633, 1.4903449189185998, 7.6100616354878546e-22, 4.0697286137608962e-22, 1.1779051922755114e-21, 0.047022142101132834]
    q42: [0.047022142101132834, 0.15997431311088225, 1.8, 1.0937279135441444, 1.8, 0.96888302505515633]
properties:
  dtheta_plus: 0.7188776533523521
  step_length: 0.59999999999999987
  step_height: 0.10000000000000001
  step_duration: 1.4041816142020995
  speed: 0.42729515465201334
  max_abs_torque: 118.44482682367772
  min_normal_force_mg: 1.0090662878961605
  max_friction_ratio: 0.40535688155939981
  swing_clearance_mid: 0.2145736565708613
  cost_of_transport: 0.61831489015020502
  torque_cost: 7331.4584625552379
  zero_dynamics_eigenvalue: 0.40991278843622175
  impact_friction_ratio: 0.15639723125063371
  liftoff_velocity: 0.085830188918259748
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7331.46
  max_constraint_violation: 2.36547e-06
  feasible: true
  evaluations: 4511
  seconds: 0.737337
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 1.94393e-07
  constraint.eigenvalue: -0.490087
  constraint.phase_velocity: -1.21971
  constraint.torque_q31: -0.685404
  constraint.torque_q32: -0.784912
  constraint.torque_q41: -0.384147
  constraint.torque_q42: -0.969542
  constraint.normal_force: -0.809066
  constraint.friction+: -0.128439
  constraint.friction-: -0.19096
  constraint.torso: 2.36547e-06
  constraint.reach: -0.4
  constraint.clearance: -4.41178e-08
  constraint.corner_current_back: -3.10902
  constraint.corner_target_near: -0.548631
  constraint.clearance_mid: -3.29147
  constraint.swing_descent: -12.3273
  constraint.impact_friction+: -0.648514
  constraint.impact_friction-: -0.339476
  constraint.liftoff: -0.0812329
  constraint.speed_min: -0.424314
