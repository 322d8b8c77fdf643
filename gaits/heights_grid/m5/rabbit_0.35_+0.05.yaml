format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27420412682087075
  theta_minus: 0.18138417708460997
bezier:
  degree: 5
  coefficients:
    q31: [-0.89502376301000641, -0.83659964631813977, -0.44649019924954736, 0.19868391271474928, -0.22105565925214188, -0.22290846368799738]
    q32: [-0.22290846368799738, -0.40049960818033109, -0.6472847607689971, -1.204143456270393, -1.4999970000014997, -0.89502376301000641]
    q41: [0.61954636641989647, 0.47954781860969387, 1.7373492781132954e-16, 0, 4.7559205922434455e-17, 0.18649237558683984]
    q42: [0.18649237558683984, 0.47500257935014073, 1.8, 1.8, 1.7999999999999992, 0.61954636641989647]
properties:
  dtheta_plus: 0.66408098715633279
  step_length: 0.34999999999999992
  step_height: 0.050000000000000003
  step_duration: 1.0411071308183206
  speed: 0.33618058088306091
  max_abs_torque: 42.374569593713829
  min_normal_force_mg: 0.52711251575005313
  max_friction_ratio: 0.50001500073766025
  swing_clearance_mid: 0.21449308338272938
  cost_of_transport: 0.38531800179896847
  torque_cost: 1380.3867811286518
  zero_dynamics_eigenvalue: 0.536547711034839
  impact_friction_ratio: 0.11455765767720864
  liftoff_velocity: 0.40643808691201366
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1380.39
  max_constraint_violation: 7.61637e-06
  feasible: true
  evaluations: 1158
  seconds: 0.187082
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: 8.13681e-07
  constraint.eigenvalue: -0.363452
  constraint.phase_velocity: -1.32861
  constraint.torque_q31: -0.927236
  constraint.torque_q32: -0.920196
  constraint.torque_q41: -0.939354
  constraint.torque_q42: -0.954178
  constraint.normal_force: -0.327113
  constraint.friction+: 7.61637e-06
  constraint.friction-: -0.396641
  constraint.torso: -0.424281
  constraint.reach: -0.4
  constraint.clearance: 7.75584e-07
  constraint.corner_current_back: -4.05269
  constraint.corner_target_near: -0.523191
  constraint.clearance_mid: -3.28986
  constraint.swing_descent: -16.7214
  constraint.impact_friction+: -0.610564
  constraint.impact_friction-: -0.382938
  constraint.liftoff: -0.417604
  constraint.speed_min: -0.120597
