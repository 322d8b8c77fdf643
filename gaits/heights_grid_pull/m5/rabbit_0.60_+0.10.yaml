format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42534192711141916
  theta_minus: 0.40055354248799108
bezier:
  degree: 5
  coefficients:
    q31: [-1.2634529247068647, -2.0342316147003343, -0.52109725103596083, 0.56243660486572389, 0.35021935658497616, 0.038527765515231016]
    q32: [0.038527765515231016, -0.56620887139661358, 0.90978794194876778, -1.5, -1.4999934707201741, -1.2634529247068647]
    q41: [1.0183806808895355, 1.4604883563895403, 0.02231770401113746, 0.12212349831816101, 0, 0.066210239644164601]
    q42: [0.066210239644164601, 0.20614807591437756, 1.799713847280517, 1.7977442097123437, 1.8, 1.0183806808895355]
properties:
  dtheta_plus: 0.70528320552110557
  step_length: 0.59999999999999987
  step_height: 0.10000000000000001
  step_duration: 1.3572803246775911
  speed: 0.44206048602562931
  max_abs_torque: 94.191175099623393
  min_normal_force_mg: 0.7688420553173696
  max_friction_ratio: 0.40152319666712788
  swing_clearance_mid: 0.22623010715309072
  cost_of_transport: 0.56402559043177469
  torque_cost: 5137.6883308696206
  zero_dynamics_eigenvalue: 0.39301303503528395
  impact_friction_ratio: 0.031565288132713629
  liftoff_velocity: 0.11508031751553188
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height 0.1 m, degree 5, started from gaits/heights_grid_pull/m10/rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5137.69
  max_constraint_violation: 1.7061e-06
  feasible: true
  evaluations: 1994
  seconds: 0.521013
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: -1.7061e-06
  constraint.eigenvalue: -0.506987
  constraint.phase_velocity: -1.79919
  constraint.torque_q31: -0.799858
  constraint.torque_q32: -0.85705
  constraint.torque_q41: -0.606771
  constraint.torque_q42: -0.979212
  constraint.normal_force: -0.568842
  constraint.friction+: -0.190245
  constraint.friction-: -0.151935
  constraint.torso: 9.81992e-12
  constraint.contact_pull: -0.201069
  constraint.reach: -0.4
  constraint.clearance: -2.10273e-11
  constraint.corner_current_back: -4.16387
  constraint.corner_target_near: -2.16571
  constraint.clearance_mid: -3.5246
  constraint.swing_descent: -15.6228
  constraint.touchdown_forward: -0.00216589
  constraint.impact_friction+: -0.468202
  constraint.impact_friction-: -0.531301
  constraint.liftoff: -0.114044
  constraint.speed_min: -0.473565
