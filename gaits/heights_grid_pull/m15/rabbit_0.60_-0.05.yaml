format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30269337847596678
  theta_minus: 0.46895599599477061
bezier:
  degree: 5
  coefficients:
    q31: [-0.25787830948098606, -0.29026971480531072, 0.080906489591726249, 0.070449263965520301, 0.36501235312791447, 0.51304935397946683]
    q32: [0.51304935397946683, 0.40784214260005974, 0.025483805328912673, -1.4364237411144538, -0.39643198636042287, -0.25787830948098606]
    q41: [0.02161649931496579, 0.11665585744269334, 1.3935038726131212e-15, 9.0896893844718909e-16, 1.0670785547227035e-14, 0.023059921335534788]
    q42: [0.023059921335534788, 0.19522897720333929, 0.84420079353128097, 1.7999999999998264, 6.9108718608027675e-18, 0.02161649931496579]
properties:
  dtheta_plus: 0.92587156760740297
  step_length: 0.60000000000000009
  step_height: -0.050000000000000003
  step_duration: 1.3805100491317908
  speed: 0.43462197205832936
  max_abs_torque: 42.112481873488711
  min_normal_force_mg: 1.0818316223064885
  max_friction_ratio: 0.43048665191441182
  swing_clearance_mid: 0.069735437168749914
  cost_of_transport: 0.18003690475003106
  torque_cost: 877.63495616652517
  zero_dynamics_eigenvalue: 0.52253657431267342
  impact_friction_ratio: 0.28368808874809565
  liftoff_velocity: 0.48312941188580538
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 877.633
  max_constraint_violation: 3.96599e-06
  feasible: true
  evaluations: 785
  seconds: 0.18886
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.42274e-06
  constraint.eigenvalue: -0.377463
  constraint.phase_velocity: -0.342063
  constraint.torque_q31: -0.921179
  constraint.torque_q32: -0.955702
  constraint.torque_q41: -0.977182
  constraint.torque_q42: -0.989878
  constraint.normal_force: -0.881878
  constraint.friction+: -0.0824154
  constraint.friction-: -0.435332
  constraint.torso: -0.907294
  constraint.contact_pull: 3.96599e-06
  constraint.reach: -0.4
  constraint.clearance: -3.18011e-06
  constraint.corner_previous_front: -0.0230657
  constraint.corner_current_front: -0.988324
  constraint.clearance_mid: -0.394709
  constraint.swing_descent: -4.84269
  constraint.touchdown_forward: -2.80433e-07
  constraint.impact_friction+: -0.753937
  constraint.impact_friction-: -0.2081
  constraint.liftoff: -0.299876
  constraint.speed_min: -0.448776
