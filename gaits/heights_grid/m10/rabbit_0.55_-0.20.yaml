format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12524895308972001
  theta_minus: 0.65022656173002014
bezier:
  degree: 5
  coefficients:
    q31: [-0.077056644333559424, 0.15581826007743543, 0.057689635739977901, 0.35568862446313804, 0.32775770187315806, 0.38687372300392719]
    q32: [0.38687372300392719, 0.30948708490597049, -0.48773464319317744, -0.4388939647016234, -0.40049119771643227, -0.077056644333559424]
    q41: [0.13097917084523453, -0.081649877228542861, 5.1328595181944698e-17, 0.18425378141541807, 0.53298810180054512, 0.75406946580974166]
    q42: [0.75406946580974166, 1.0586757520639776, 1.8, 1.8, 1.2461305434487857, 0.13097917084523453]
properties:
  dtheta_plus: 1.0802268858004211
  step_length: 0.55000000000000016
  step_height: -0.20000000000000001
  step_duration: 0.60404437262446975
  speed: 0.9105291348222383
  max_abs_torque: 38.574363956442987
  min_normal_force_mg: 0.19882263284761975
  max_friction_ratio: 0.3369512925925921
  swing_clearance_mid: 0.24197193261270394
  cost_of_transport: 0.25128789218376585
  torque_cost: 201.94007327621756
  zero_dynamics_eigenvalue: 0.26922850970903939
  impact_friction_ratio: 0.21682198466878352
  liftoff_velocity: 0.71930605268359371
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 201.94
  max_constraint_violation: 6.46341e-06
  feasible: true
  evaluations: 579
  seconds: 0.0947855
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -6.46341e-06
  constraint.eigenvalue: -0.630771
  constraint.phase_velocity: -17.2076
  constraint.torque_q31: -0.994919
  constraint.torque_q32: -0.987967
  constraint.torque_q41: -0.991755
  constraint.torque_q42: -0.933867
  constraint.normal_force: 4.27987e-06
  constraint.friction+: -0.0699424
  constraint.friction-: -0.111619
  constraint.torso: -0.81053
  constraint.reach: -0.4
  constraint.clearance: -4.09878e-08
  constraint.corner_previous_front: -0.0142672
  constraint.corner_current_front: -3.84799
  constraint.clearance_mid: -3.83944
  constraint.swing_descent: -5.44194
  constraint.impact_friction+: -0.700544
  constraint.impact_friction-: -0.276748
  constraint.liftoff: -0.259165
  constraint.speed_min: -2.03511
