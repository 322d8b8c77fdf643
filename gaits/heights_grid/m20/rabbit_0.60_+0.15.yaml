format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4661114306841625
  theta_minus: 0.38902013009748948
bezier:
  degree: 5
  coefficients:
    q31: [-1.3934225415041854, -2.1242674166189826, -0.51542431607949579, 0.095664274609854535, -0.14786022457702361, 0.029157385544180847]
    q32: [0.029157385544180847, 0.15356022297833116, 1.5, -1.5, -1.4728491022075567, -1.3934225415041854]
    q41: [1.2, 1.5811657004761452, 0.10416592815049473, 5.9424655205809508e-21, 1.2138595761434272, 0.065103267466571177]
    q42: [0.065103267466571177, -1.2557620056279961, 1.8, 1.3547855555108759, 1.8, 1.2]
properties:
  dtheta_plus: 0.71644698365476067
  step_length: 0.59999999999999998
  step_height: 0.14999999999999999
  step_duration: 1.3224911434733519
  speed: 0.45368923864713195
  max_abs_torque: 151.99868086883936
  min_normal_force_mg: 0.38214511376117177
  max_friction_ratio: 0.41449297601061835
  swing_clearance_mid: 0.19139683120469905
  cost_of_transport: 0.96122688694787251
  torque_cost: 14884.151893780327
  zero_dynamics_eigenvalue: 0.45688579648515559
  impact_friction_ratio: 0.084141483113232843
  liftoff_velocity: 0.046429565655031535
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 14884.1
  max_constraint_violation: 7.22736e-06
  feasible: true
  evaluations: 3655
  seconds: 0.695759
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -3.01011e-06
  constraint.eigenvalue: -0.443114
  constraint.phase_velocity: -2.33801
  constraint.torque_q31: -0.555745
  constraint.torque_q32: -0.834319
  constraint.torque_q41: 7.22736e-06
  constraint.torque_q42: -0.964586
  constraint.normal_force: -0.182142
  constraint.friction+: -0.349469
  constraint.friction-: -0.0326732
  constraint.torso: -2.23563e-10
  constraint.reach: -0.4
  constraint.clearance: 9.95648e-11
  constraint.corner_current_back: -2.75461
  constraint.corner_target_near: -1.20502
  constraint.clearance_mid: -2.82794
  constraint.swing_descent: -14.3365
  constraint.impact_friction+: -0.414394
  constraint.impact_friction-: -0.582085
  constraint.liftoff: -0.0555274
  constraint.speed_min: -0.512342
