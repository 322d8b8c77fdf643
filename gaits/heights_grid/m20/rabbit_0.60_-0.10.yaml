format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22653566089733074
  theta_minus: 0.55547272523570579
bezier:
  degree: 5
  coefficients:
    q31: [-0.25488316737691696, -0.018303352104110188, 0.087579501230168694, 0.10183202450187483, 0.34366237102230651, 0.51916209668753255]
    q32: [0.51916209668753255, 0.41826930081469976, 0.016975668928482776, -0.88704792420875045, -0.71744598853677832, -0.25488316737691696]
    q41: [0.1326411670738209, -0.041468543823575982, 6.2400520177530281e-18, 0, 0, 0.14856741121099498]
    q42: [0.14856741121099498, 0.56586316726345087, 1.4194573773101675, 1.8, 1.3003748576734984, 0.1326411670738209]
properties:
  dtheta_plus: 1.2052417206889598
  step_length: 0.59999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.70590189027629902
  speed: 0.84997647444342772
  max_abs_torque: 27.693583441115223
  min_normal_force_mg: 0.3368416432438
  max_friction_ratio: 0.50002663717607387
  swing_clearance_mid: 0.20109930224938841
  cost_of_transport: 0.17796521539261237
  torque_cost: 121.24435347428673
  zero_dynamics_eigenvalue: 0.38451865970116217
  impact_friction_ratio: 0.31604513177668886
  liftoff_velocity: 0.70349306254079536
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 121.244
  max_constraint_violation: 8.99754e-06
  feasible: true
  evaluations: 4829
  seconds: 0.797633
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 6.48837e-07
  constraint.eigenvalue: -0.515481
  constraint.phase_velocity: -14.1298
  constraint.torque_q31: -0.995039
  constraint.torque_q32: -0.99199
  constraint.torque_q41: -0.999488
  constraint.torque_q42: -0.965914
  constraint.normal_force: -0.136842
  constraint.friction+: 8.99754e-06
  constraint.friction-: -0.336851
  constraint.torso: -0.902747
  constraint.clearance: 9.79484e-07
  constraint.corner_previous_front: -0.25682
  constraint.corner_current_front: -3.05118
  constraint.clearance_mid: -3.02199
  constraint.swing_descent: -2.91436
  constraint.impact_friction+: -0.778109
  constraint.impact_friction-: -0.175403
  constraint.liftoff: -0.292257
  constraint.speed_min: -1.83325
