format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14123463225073929
  theta_minus: 0.68994388283588226
bezier:
  degree: 5
  coefficients:
    q31: [-0.09332356066909997, 0.13344123767262131, 0.012578862028779326, 0.38327457373369872, 0.39999064758475145, 0.50091139630143866]
    q32: [0.50091139630143866, 0.39553008032552139, -0.49818479814268707, -0.50031467023128773, -0.46812794599116953, -0.09332356066909997]
    q41: [0.11119480770498893, -0.073958904469616588, 2.1499964132030416e-16, 0.052355491824720359, 0.38778415153207801, 0.58508192393715475]
    q42: [0.58508192393715475, 0.94520816786955275, 1.8, 1.7999999999999998, 1.3388894310078314, 0.11119480770498893]
properties:
  dtheta_plus: 1.1692370605123334
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 0.6028608698635346
  speed: 0.99525451060676384
  max_abs_torque: 43.530666604838579
  min_normal_force_mg: 0.19666336935087911
  max_friction_ratio: 0.36815700331415663
  swing_clearance_mid: 0.24372201360780818
  cost_of_transport: 0.25147789175864166
  torque_cost: 200.29124953443062
  zero_dynamics_eigenvalue: 0.28332496734398621
  impact_friction_ratio: 0.22079597733995074
  liftoff_velocity: 0.75149732192786445
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 200.291
  max_constraint_violation: 9.83404e-06
  feasible: true
  evaluations: 647
  seconds: 0.11233
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -9.83404e-06
  constraint.eigenvalue: -0.616675
  constraint.phase_velocity: -20.2669
  constraint.torque_q31: -0.994923
  constraint.torque_q32: -0.987478
  constraint.torque_q41: -0.985063
  constraint.torque_q42: -0.915781
  constraint.normal_force: 8.17563e-06
  constraint.friction+: -0.0627512
  constraint.friction-: -0.121093
  constraint.torso: -0.827486
  constraint.reach: -0.4
  constraint.clearance: -3.64254e-07
  constraint.corner_previous_front: -0.00837845
  constraint.corner_current_front: -3.95257
  constraint.clearance_mid: -3.87444
  constraint.swing_descent: -4.71448
  constraint.impact_friction+: -0.703844
  constraint.impact_friction-: -0.272637
  constraint.liftoff: -0.261537
  constraint.speed_min: -2.31754
