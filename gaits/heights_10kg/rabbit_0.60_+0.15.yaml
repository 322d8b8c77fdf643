format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.48106539338319965
  theta_minus: 0.37190005603399989
bezier:
  degree: 5
  coefficients:
    q31: [-1.6583264353019969, -2.4014520134298669, -1.4844190371643171, 0.39685546760455609, -0.24375010528551341, -0.29179776471715047]
    q32: [-0.29179776471715047, -0.42487360433364307, 0.90653766417353565, -0.87792334110342973, -1.4999998708031019, -1.6583264353019969]
    q41: [1.1573728144382114, 1.5115045165733063, 4.2737062915602125e-08, 8.726755462434442e-23, 0.91464104571038718, 0.13024637210291737]
    q42: [0.13024637210291737, -0.74032013782420292, 1.799999897319889, 0.82655717665106376, 1.792855279065166, 1.1573728144382114]
properties:
  dtheta_plus: 0.79715529084775627
  step_length: 0.59999999999999987
  step_height: 0.14999999999999999
  step_duration: 1.3594971043969528
  speed: 0.44133966748399106
  max_abs_torque: 149.99997929196027
  min_normal_force_mg: 0.58133220159392318
  max_friction_ratio: 0.48759609189509567
  swing_clearance_mid: 0.25258332011113011
  cost_of_transport: 0.69609034227045608
  torque_cost: 9386.5066497429907
  zero_dynamics_eigenvalue: 0.41268483633084713
  impact_friction_ratio: 0.15961557868240289
  liftoff_velocity: 0.055588601639721777
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9386.51
  max_constraint_violation: 2.52751e-07
  feasible: true
  evaluations: 2006
  seconds: 0.522484
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 2.52751e-07
  constraint.eigenvalue: -0.487315
  constraint.phase_velocity: -3.37063
  constraint.torque_q31: -0.67595
  constraint.torque_q32: -0.634493
  constraint.torque_q41: -7.94585e-07
  constraint.torque_q42: -0.931112
  constraint.normal_force: -0.381332
  constraint.friction+: -0.259724
  constraint.friction-: -0.0253353
  constraint.clearance: 1.42932e-07
  constraint.corner_current_back: -2.40083
  constraint.corner_target_near: -0.291025
  constraint.clearance_mid: -4.05167
  constraint.swing_descent: -10.4587
  constraint.impact_friction+: -0.65137
  constraint.impact_friction-: -0.33613
  constraint.liftoff: -0.0616779
