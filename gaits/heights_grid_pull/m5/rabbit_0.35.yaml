format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21954335257115376
  theta_minus: 0.22316182254811343
bezier:
  degree: 5
  coefficients:
    q31: [-0.35176840123053599, -0.2471306943944151, -0.13529214989804741, 0.25891433541594505, 0.092781443970234745, 0.10046563534211544]
    q32: [0.10046563534211544, 0.034030147247481837, -0.38492390366983936, -0.51667240536430592, -0.58141432420953065, -0.35176840123053599]
    q41: [0.18002603015194696, 0.07244644771417412, 0, 0, 2.5113668458729813e-16, 0.16096830724517849]
    q42: [0.16096830724517849, 0.37430449396736043, 1.8, 0.6454242483089192, 0.4602833103315444, 0.18002603015194696]
properties:
  dtheta_plus: 0.71381478460448711
  step_length: 0.34999999999999998
  step_duration: 1.1666669637516234
  speed: 0.29999992360674488
  max_abs_torque: 18.890922809294338
  min_normal_force_mg: 0.75005728033775065
  max_friction_ratio: 0.36286391987357636
  swing_clearance_mid: 0.081876641491142543
  cost_of_transport: 0.10330640457713035
  torque_cost: 420.91536050038098
  zero_dynamics_eigenvalue: 0.72139584770268106
  impact_friction_ratio: 0.13281947699345548
  liftoff_velocity: 0.31910770552468648
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 420.914
  max_constraint_violation: 4.27396e-06
  feasible: true
  evaluations: 467
  seconds: 0.118248
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.58463e-06
  constraint.eigenvalue: -0.178604
  constraint.phase_velocity: -0.111064
  constraint.torque_q31: -0.984139
  constraint.torque_q32: -0.9926
  constraint.torque_q41: -0.992815
  constraint.torque_q42: -0.993346
  constraint.normal_force: -0.550056
  constraint.friction+: -0.102859
  constraint.friction-: -0.344593
  constraint.torso: -0.904111
  constraint.contact_pull: 4.27396e-06
  constraint.reach: -0.4
  constraint.clearance: 1.04687e-12
  constraint.clearance_mid: -0.637533
  constraint.swing_descent: -4.2074
  constraint.touchdown_forward: -4.86278e-12
  constraint.impact_friction+: -0.62731
  constraint.impact_friction-: -0.363984
  constraint.liftoff: -0.347276
  constraint.speed_min: -2.16141e-05
