format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33709300383952889
  theta_minus: 0.24784881970953457
bezier:
  degree: 5
  coefficients:
    q31: [-0.96318942104696514, -1.0606181785068782, -0.41653357602690383, 0.3351245447695182, -0.19133038463003293, -0.14192768031864711]
    q32: [-0.14192768031864711, -0.33498687754081613, -0.12751225493922905, -0.74304455141247616, -1.5, -0.96318942104696514]
    q41: [0.56869894519280906, 0.61487427469076272, 0, 0, 4.5771890701360263e-16, 0.096059110834299896]
    q42: [0.096059110834299896, 0.30146326383061878, 1.7999999999999996, 1.8, 1.7999999999999998, 0.56869894519280906]
properties:
  dtheta_plus: 0.71311639652467951
  step_length: 0.4499999999999999
  step_height: 0.050000000000000003
  step_duration: 1.2856219741545438
  speed: 0.35002513106228667
  max_abs_torque: 58.094364056279908
  min_normal_force_mg: 0.94316941462453929
  max_friction_ratio: 0.37033236674173914
  swing_clearance_mid: 0.23129832717849647
  cost_of_transport: 0.34634599087751572
  torque_cost: 2194.7420023350214
  zero_dynamics_eigenvalue: 0.56350807222102417
  impact_friction_ratio: 0.26889797979403057
  liftoff_velocity: 0.2952682074955188
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2194.74
  max_constraint_violation: 1.2629e-06
  feasible: true
  evaluations: 2026
  seconds: 0.497842
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.2629e-06
  constraint.eigenvalue: -0.336492
  constraint.phase_velocity: -0.551241
  constraint.torque_q31: -0.852936
  constraint.torque_q32: -0.926641
  constraint.torque_q41: -0.898533
  constraint.torque_q42: -0.978105
  constraint.normal_force: -0.743169
  constraint.friction+: -0.122298
  constraint.friction-: -0.422405
  constraint.torso: -0.335132
  constraint.clearance: 1.92605e-09
  constraint.corner_current_back: -4.34195
  constraint.corner_target_near: -0.00244352
  constraint.clearance_mid: -3.62597
  constraint.swing_descent: -10.9719
  constraint.impact_friction+: -0.742522
  constraint.impact_friction-: -0.223174
  constraint.liftoff: -0.266567
  constraint.speed_min: -0.166764
