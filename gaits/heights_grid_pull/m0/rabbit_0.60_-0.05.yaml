format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30234318029645257
  theta_minus: 0.4694099095470996
bezier:
  degree: 5
  coefficients:
    q31: [-0.16743816679644338, -0.43961117825172658, 0.033651144142411049, 0.50705976863234803, 0.65262154937741634, 0.62289165382104794]
    q32: [0.62289165382104794, 0.34437687099102954, -0.30258681532778781, -0.96432576479084886, -0.10877541515370734, -0.16743816679644338]
    q41: [0.052873602550486537, 0.24581641909411076, 0, 4.4969703847354235e-21, 1.1679810857370506e-16, 0.015720141002608254]
    q42: [0.015720141002608254, 0.15289288407839879, 1.7999999999999232, 1.8, 8.0981087821473024e-16, 0.052873602550486537]
properties:
  dtheta_plus: 0.86194589351010686
  step_length: 0.60000000000000009
  step_height: -0.050000000000000003
  step_duration: 1.2292254613862166
  speed: 0.48811224535112607
  max_abs_torque: 45.340795304971941
  min_normal_force_mg: 0.81279816736142307
  max_friction_ratio: 0.38264020399760046
  swing_clearance_mid: 0.12792798269892669
  cost_of_transport: 0.16001982834383219
  torque_cost: 1010.2356427444314
  zero_dynamics_eigenvalue: 0.59788995651168586
  impact_friction_ratio: 0.26217946932340108
  liftoff_velocity: 0.43927266358111522
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1010.23
  max_constraint_violation: 3.70387e-06
  feasible: true
  evaluations: 886
  seconds: 0.225192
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
  constraint.periodicity: -2.40253e-06
  constraint.eigenvalue: -0.30211
  constraint.phase_velocity: -1.52973
  constraint.torque_q31: -0.90901
  constraint.torque_q32: -0.979931
  constraint.torque_q41: -0.972899
  constraint.torque_q42: -0.993479
  constraint.normal_force: -0.612798
  constraint.friction+: -0.0998421
  constraint.friction-: -0.319427
  constraint.torso: -0.560323
  constraint.contact_pull: 3.70387e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0825423
  constraint.corner_previous_front: -0.165858
  constraint.corner_current_front: -2.13118
  constraint.clearance_mid: -1.55856
  constraint.swing_descent: -4.80851
  constraint.touchdown_forward: -4.72111e-07
  constraint.impact_friction+: -0.737262
  constraint.impact_friction-: -0.230045
  constraint.liftoff: -0.321438
  constraint.speed_min: -0.627087
