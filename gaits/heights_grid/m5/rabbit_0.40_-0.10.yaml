format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12941343598792021
  theta_minus: 0.40558503470950874
bezier:
  degree: 5
  coefficients:
    q31: [-0.10753226062953275, 0.089935347938225413, 0.079258668690322734, 0.23524501193482775, 0.17483697174420137, 0.14705761908640919]
    q32: [0.14705761908640919, 0.015451317687183996, -0.4666971238080545, -0.64348069380323469, -0.35461571713348999, -0.10753226062953275]
    q41: [0.13046143079986772, -0.059792046849751118, 0, 9.2337761497710653e-17, 0.38743320309815255, 0.69127861276284175]
    q42: [0.69127861276284175, 1.1065848934995111, 1.8, 1.8, 0.90512422152446748, 0.13046143079986772]
properties:
  dtheta_plus: 0.8713638787688841
  step_length: 0.40000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.60141551897531975
  speed: 0.66509756961628186
  max_abs_torque: 9.94954245983185
  min_normal_force_mg: 0.19219288315539018
  max_friction_ratio: 0.3214933204026898
  swing_clearance_mid: 0.22227480442409309
  cost_of_transport: 0.15558021187463539
  torque_cost: 80.307048181258239
  zero_dynamics_eigenvalue: 0.35504907634766492
  impact_friction_ratio: 0.22452155684540348
  liftoff_velocity: 0.74616844533423055
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 80.3065
  max_constraint_violation: 6.89733e-06
  feasible: true
  evaluations: 697
  seconds: 0.167395
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -6.89733e-06
  constraint.eigenvalue: -0.544951
  constraint.phase_velocity: -9.20517
  constraint.torque_q31: -0.998863
  constraint.torque_q32: -0.996604
  constraint.torque_q41: -0.9956
  constraint.torque_q42: -0.995718
  constraint.normal_force: 2.77146e-06
  constraint.friction+: -0.0518196
  constraint.friction-: -0.146966
  constraint.torso: -0.854814
  constraint.clearance: -1.12065e-07
  constraint.corner_previous_front: -0.254388
  constraint.corner_current_front: -3.11063
  constraint.clearance_mid: -3.4455
  constraint.swing_descent: -5.8624
  constraint.impact_friction+: -0.706923
  constraint.impact_friction-: -0.268787
  constraint.liftoff: -0.407616
  constraint.speed_min: -1.21701
