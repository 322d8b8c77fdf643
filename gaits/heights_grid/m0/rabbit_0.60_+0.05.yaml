format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40255339084820541
  theta_minus: 0.39376142017197069
bezier:
  degree: 5
  coefficients:
    q31: [-1.1917936359966346, -1.6959323831572031, -0.61592172068232343, 0.7558416124330144, 0.023744005807207477, -0.060608764684572825]
    q32: [-0.060608764684572825, -0.46200121760982488, -0.52006500412165679, -0.61776782763526616, -1.5, -1.1917936359966346]
    q41: [0.72268394994619745, 1.1006424088797031, 2.4460044433020866e-16, 8.7791962674626692e-16, 3.4262398013141725e-17, 0.052943829362426142]
    q42: [0.052943829362426142, 0.22224713521099124, 1.8, 1.7999999999999996, 1.8, 0.72268394994619745]
properties:
  dtheta_plus: 0.80657137995778982
  step_length: 0.6000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.2477122839912163
  speed: 0.4808800936708772
  max_abs_torque: 52.273602074390986
  min_normal_force_mg: 0.50063657834585418
  max_friction_ratio: 0.49999532775822914
  swing_clearance_mid: 0.21160481284384297
  cost_of_transport: 0.28523563182542466
  torque_cost: 1614.2716652975225
  zero_dynamics_eigenvalue: 0.3882460452933193
  impact_friction_ratio: 0.27458720395471919
  liftoff_velocity: 0.24082495805551518
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1614.26
  max_constraint_violation: 9.36774e-06
  feasible: true
  evaluations: 1089
  seconds: 0.177238
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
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
  constraint.periodicity: -9.36774e-06
  constraint.eigenvalue: -0.511754
  constraint.phase_velocity: -2.98154
  constraint.torque_q31: -0.879165
  constraint.torque_q32: -0.988759
  constraint.torque_q41: -0.940636
  constraint.torque_q42: -0.992422
  constraint.normal_force: -0.300635
  constraint.friction+: -1.7297e-06
  constraint.friction-: -0.285419
  constraint.torso: 6.51884e-06
  constraint.reach: -0.4
  constraint.clearance: -8.3849e-07
  constraint.corner_current_back: -4.06937
  constraint.corner_target_near: -0.0962031
  constraint.clearance_mid: -3.2321
  constraint.swing_descent: -10.6568
  constraint.impact_friction+: -0.74694
  constraint.impact_friction-: -0.217367
  constraint.liftoff: -0.184437
  constraint.speed_min: -0.603051
