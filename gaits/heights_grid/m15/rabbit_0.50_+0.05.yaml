format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36248703600400856
  theta_minus: 0.28952537206604795
bezier:
  degree: 5
  coefficients:
    q31: [-0.99650360236159341, -1.1993373438945907, -0.43395919162897617, 0.3912347452294932, -0.13462233408407231, -0.080770877828128695]
    q32: [-0.080770877828128695, -0.29459224766912318, -0.092019118622676518, -0.78989395110059535, -1.5, -0.99650360236159341]
    q41: [0.58352305001423432, 0.74743744796016398, 3.5789683120335952e-17, 1.5940482440968129e-16, 9.7348226078515857e-17, 0.056082417087417805]
    q42: [0.056082417087417805, 0.21828661833431612, 1.7999999999999998, 1.7999999999999903, 1.7999999999999992, 0.58352305001423432]
properties:
  dtheta_plus: 0.73857123698741056
  step_length: 0.50000000000000011
  step_height: 0.050000000000000003
  step_duration: 1.3067501378131348
  speed: 0.38262861853357621
  max_abs_torque: 61.93653554048224
  min_normal_force_mg: 0.9584094911505181
  max_friction_ratio: 0.4015292103205958
  swing_clearance_mid: 0.22662518396368242
  cost_of_transport: 0.3330228727100531
  torque_cost: 2335.1200210152024
  zero_dynamics_eigenvalue: 0.53155771145576824
  impact_friction_ratio: 0.29081518670001177
  liftoff_velocity: 0.2639722354409571
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2335.11
  max_constraint_violation: 2.63696e-06
  feasible: true
  evaluations: 563
  seconds: 0.0882591
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.63696e-06
  constraint.eigenvalue: -0.368442
  constraint.phase_velocity: -0.927137
  constraint.torque_q31: -0.830214
  constraint.torque_q32: -0.956163
  constraint.torque_q41: -0.901403
  constraint.torque_q42: -0.981175
  constraint.normal_force: -0.758409
  constraint.friction+: -0.0943749
  constraint.friction-: -0.404655
  constraint.torso: -0.296308
  constraint.clearance: -1.74568e-09
  constraint.corner_current_back: -4.29919
  constraint.corner_target_near: -9.88221e-10
  constraint.clearance_mid: -3.5325
  constraint.swing_descent: -10.1934
  constraint.impact_friction+: -0.759356
  constraint.impact_friction-: -0.200863
  constraint.liftoff: -0.224517
  constraint.speed_min: -0.275459
