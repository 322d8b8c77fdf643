format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29827661211951301
  theta_minus: 0.22167420492268347
bezier:
  degree: 5
  coefficients:
    q31: [-0.80919558631656663, -0.88218258625136559, -0.4670220403521273, 0.50715179057714477, -0.031127809295198136, -0.032010014098450362]
    q32: [-0.032010014098450362, -0.27459050276318675, -0.31430439746448341, -1.5, -1.5, -0.80919558631656663]
    q41: [0.60842938083100384, 0.50637589190230847, 1.2454274954318462e-16, 2.5736926777672638e-15, 5.1304598408730097e-15, 0.093959870479164306]
    q42: [0.093959870479164306, 0.28675610804664686, 1.8, 1.7522186032292419, 1.7723074471160802, 0.60842938083100384]
properties:
  dtheta_plus: 0.5947310523628454
  step_length: 0.39999999999999997
  step_height: 0.050000000000000003
  step_duration: 1.2982233875144384
  speed: 0.30811338314112086
  max_abs_torque: 52.070288348059968
  min_normal_force_mg: 1.071901345391721
  max_friction_ratio: 0.28154820114325108
  swing_clearance_mid: 0.20231589624999047
  cost_of_transport: 0.39913993913586004
  torque_cost: 2460.8507270186824
  zero_dynamics_eigenvalue: 0.59585034479570431
  impact_friction_ratio: 0.028059715408275426
  liftoff_velocity: 0.30266703738086331
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2460.85
  max_constraint_violation: 2.69445e-06
  feasible: true
  evaluations: 1361
  seconds: 0.226892
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: -2.69445e-06
  constraint.eigenvalue: -0.30415
  constraint.phase_velocity: -0.69141
  constraint.torque_q31: -0.880897
  constraint.torque_q32: -0.96907
  constraint.torque_q41: -0.897584
  constraint.torque_q42: -0.983356
  constraint.normal_force: -0.8719
  constraint.friction+: -0.234158
  constraint.friction-: -0.421083
  constraint.torso: -0.495133
  constraint.contact_pull: -0.589243
  constraint.reach: -0.201255
  constraint.clearance: 4.52036e-09
  constraint.corner_current_back: -3.39818
  constraint.corner_target_near: -3.34006
  constraint.clearance_mid: -3.04632
  constraint.swing_descent: -17.3375
  constraint.touchdown_forward: 9.84943e-09
  constraint.impact_friction+: -0.527852
  constraint.impact_friction-: -0.471755
  constraint.liftoff: -0.335564
  constraint.speed_min: -0.0270791
