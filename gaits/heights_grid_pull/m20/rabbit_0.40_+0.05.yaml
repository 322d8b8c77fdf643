format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30009704073959337
  theta_minus: 0.21966321398109934
bezier:
  degree: 5
  coefficients:
    q31: [-0.81592654523319497, -0.92484250436490922, -0.40228788904843549, 0.41563345859729817, -0.038153262446502717, -0.042071256645905469]
    q32: [-0.042071256645905469, -0.30582547310343755, -0.070060342122242283, -1.5, -1.5, -0.81592654523319497]
    q41: [0.60166441963843231, 0.52868469666801721, 0, 1.1012785642252232e-13, 1.627441484662118e-13, 0.093474351905238839]
    q42: [0.093474351905238839, 0.29084507266849247, 1.8, 1.6312106455721778, 1.7597897295354386, 0.60166441963843231]
properties:
  dtheta_plus: 0.56384723514735657
  step_length: 0.40000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.3259083691217604
  speed: 0.30167997224796711
  max_abs_torque: 58.876411671018246
  min_normal_force_mg: 1.2538285223026124
  max_friction_ratio: 0.24685288176867703
  swing_clearance_mid: 0.19015704137352857
  cost_of_transport: 0.43005856271832166
  torque_cost: 3085.4727182449765
  zero_dynamics_eigenvalue: 0.61470250280596761
  impact_friction_ratio: 0.03254239469743718
  liftoff_velocity: 0.27131471279682962
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3085.47
  max_constraint_violation: 2.9194e-06
  feasible: true
  evaluations: 1464
  seconds: 0.235531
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
  constraint.periodicity: -2.9194e-06
  constraint.eigenvalue: -0.285297
  constraint.phase_velocity: -0.411106
  constraint.torque_q31: -0.846066
  constraint.torque_q32: -0.952347
  constraint.torque_q41: -0.867072
  constraint.torque_q42: -0.986807
  constraint.normal_force: -1.05383
  constraint.friction+: -0.317402
  constraint.friction-: -0.465231
  constraint.torso: -0.482182
  constraint.contact_pull: -0.801179
  constraint.reach: -0.257276
  constraint.clearance: -1.62911e-08
  constraint.corner_current_back: -3.40586
  constraint.corner_target_near: -3.00663
  constraint.clearance_mid: -2.80314
  constraint.swing_descent: -17.1301
  constraint.touchdown_forward: 5.89961e-08
  constraint.impact_friction+: -0.532261
  constraint.impact_friction-: -0.46721
  constraint.liftoff: -0.310457
  constraint.speed_min: -0.00563903
