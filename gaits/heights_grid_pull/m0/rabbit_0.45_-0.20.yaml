format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18089940630001727
  theta_minus: 0.48265685919193674
bezier:
  degree: 5
  coefficients:
    q31: [0.14597401736570581, -0.6682286919618099, 0.65345226490814423, 0.16503230281960332, 0.64805398476996423, 0.28265685919193689]
    q32: [0.28265685919193689, -1.0116506741868951, 0.14215983899135337, -0.4910089934316319, 0.16367848139130106, 0.14597401736570581]
    q41: [0.14625315266855388, -0.45792150488516614, 0.46626814794913041, 0.85345240533455391, 0.8946193231541355, 1.2]
    q42: [1.2, 1.5189436571587975, 1.3071740659408717, 0.99882870383783584, 0.67834232066504041, 0.14625315266855388]
properties:
  dtheta_plus: 0.30459269617210322
  step_length: 0.45000000000000012
  step_height: -0.20000000000000001
  step_duration: 1.4093387149388246
  speed: 0.31929868613559897
  max_abs_torque: 88.291791530951372
  min_normal_force_mg: 0.81940283164703853
  max_friction_ratio: 0.13457541781164489
  swing_clearance_mid: 0.084200792493331456
  cost_of_transport: 0.57448054173622387
  torque_cost: 5442.5114656956775
  zero_dynamics_eigenvalue: 0.46547243597866417
  impact_friction_ratio: 0.10972671995413227
  liftoff_velocity: 0.31033221590883908
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5442.51
  max_constraint_violation: 4.93845e-07
  feasible: true
  evaluations: 3536
  seconds: 0.629824
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: 4.19662e-07
  constraint.eigenvalue: -0.434528
  constraint.phase_velocity: -1.95899e-05
  constraint.torque_q31: -0.688221
  constraint.torque_q32: -0.982263
  constraint.torque_q41: -0.656596
  constraint.torque_q42: -0.997801
  constraint.normal_force: -0.619403
  constraint.friction+: -0.312125
  constraint.friction-: -0.362233
  constraint.torso: -0.085237
  constraint.contact_pull: 4.93845e-07
  constraint.reach: -0.4
  constraint.clearance: -1.14287e-09
  constraint.corner_previous_front: -0.0413971
  constraint.corner_current_front: -2.17337
  constraint.clearance_mid: -0.684016
  constraint.swing_descent: -8.48765
  constraint.touchdown_forward: 7.18747e-10
  constraint.impact_friction+: -0.606089
  constraint.impact_friction-: -0.387945
  constraint.liftoff: -0.253524
  constraint.speed_min: -0.064321
