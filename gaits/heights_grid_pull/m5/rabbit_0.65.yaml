format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41380569316303284
  theta_minus: 0.42512062253712574
bezier:
  degree: 5
  coefficients:
    q31: [-0.8453578632422446, -1.7392917393411855, -0.38839931806725864, 0.58807601558911993, 0.18401968711946629, 0.090996260813149821]
    q32: [0.090996260813149821, -0.59522346089234179, -0.12129432993811549, -0.85418108533564074, -0.78111587282154837, -0.8453578632422446]
    q41: [0.20083199572177632, 0.83425692859537726, 0, 0, 1.3967573300223413e-18, 0.005976379011304692]
    q42: [0.005976379011304692, 0.18164659328660709, 0.89478324143109478, 1.4785302230412156, 0.25024036345412126, 0.20083199572177632]
properties:
  dtheta_plus: 0.67723106890415186
  step_length: 0.64999999999999991
  step_duration: 1.3667665276411973
  speed: 0.47557500630468869
  max_abs_torque: 57.292403784668508
  min_normal_force_mg: 0.78614877512639114
  max_friction_ratio: 0.46566750353142933
  swing_clearance_mid: 0.063732807775620348
  cost_of_transport: 0.22066114976856344
  torque_cost: 1690.9691647330858
  zero_dynamics_eigenvalue: 0.50295226596982501
  impact_friction_ratio: 0.30573228893272042
  liftoff_velocity: 0.31892067112656658
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1690.96
  max_constraint_violation: 6.6941e-06
  feasible: true
  evaluations: 6074
  seconds: 1.54198
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -2.97161e-06
  constraint.eigenvalue: -0.397048
  constraint.phase_velocity: -2.34265
  constraint.torque_q31: -0.855235
  constraint.torque_q32: -0.994814
  constraint.torque_q41: -0.99132
  constraint.torque_q42: -0.997861
  constraint.normal_force: -0.586148
  constraint.friction+: -0.0269902
  constraint.friction-: -0.290533
  constraint.torso: -1.56341e-09
  constraint.contact_pull: 6.6941e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0226266
  constraint.clearance_mid: -0.274656
  constraint.swing_descent: -5.62928
  constraint.touchdown_forward: 8.11667e-08
  constraint.impact_friction+: -0.770525
  constraint.impact_friction-: -0.185779
  constraint.liftoff: -0.245129
  constraint.speed_min: -0.585326
