format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36337882384705766
  theta_minus: 0.21224947237563438
bezier:
  degree: 5
  coefficients:
    q31: [-1.2209725629759929, -1.9383859115789783, -0.91110847476557244, 0.022729567752232321, 0.31206207375596018, -0.24082140994480203]
    q32: [-0.24082140994480203, -1.0380968987601504, 1.5, -0.99550113333745582, -1.5, -1.2209725629759929]
    q41: [1.2000012, 1.519090124105305, 0, 0.75963690947686047, 0, 0.39095548638300215]
    q42: [0.39095548638300215, 0.89963549985188307, 1.8, 1.8, 1.799999998755589, 1.2000012]
properties:
  dtheta_plus: 0.29679022774642605
  step_length: 0.39999999999999991
  step_height: 0.14999999999999999
  step_duration: 460503.23490878352
  speed: 8.6861496223632812e-07
  max_abs_torque: 113.32644344164558
  min_normal_force_mg: 1.047324509118194
  max_friction_ratio: 0.29371335556751277
  swing_clearance_mid: 0.36315284894387728
  cost_of_transport: 1.0340430583009976
  torque_cost: 3649950718.1292567
  zero_dynamics_eigenvalue: 0.45436047992276801
  impact_friction_ratio: 0.30895369102588766
  liftoff_velocity: 0.051020635203186129
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 21898.8
  max_constraint_violation: 0.299848
  feasible: false
  evaluations: 1880
  seconds: 0.338995
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.299848
  constraint.eigenvalue: -0.44564
  constraint.phase_velocity: -0.782502
  constraint.torque_q31: 0.000159028
  constraint.torque_q32: -0.676834
  constraint.torque_q41: 0.00382669
  constraint.torque_q42: -0.967187
  constraint.normal_force: -0.647033
  constraint.friction+: -0.173332
  constraint.friction-: -0.151426
  constraint.torso: 0.00347002
  constraint.contact_pull: 0.0359001
  constraint.reach: 0.00215261
  constraint.clearance: 0.0557435
  constraint.corner_current_back: -4.68924
  constraint.corner_target_near: -1.96073
  constraint.clearance_mid: -6.26306
  constraint.swing_descent: -23.4397
  constraint.touchdown_forward: -12.9072
  constraint.impact_friction+: -0.182533
  constraint.impact_friction-: -0.772906
  constraint.liftoff: -0.128706
  constraint.speed_min: 1.51477e-05
