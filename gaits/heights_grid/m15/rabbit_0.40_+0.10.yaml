format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32009618458277095
  theta_minus: 0.22317359044111718
bezier:
  degree: 5
  coefficients:
    q31: [-1.1329404398918548, -1.6390543732125988, -0.77164876586190245, 0.12936791796844524, 0.12699833014548936, -0.22346450066344159]
    q32: [-0.22346450066344159, -0.80313914595725733, 1.5, -1.2861389211027776, -1.4856466033680169, -1.1329404398918548]
    q41: [0.94809227171909694, 1.1057384124202252, 1.3213713977167085e-19, 1.6436674341469698e-16, 0, 0.21567994331004681]
    q42: [0.21567994331004681, 0.50801648420433176, 1.8, 0.59196658296211491, 1.8, 0.94809227171909694]
properties:
  dtheta_plus: 0.44335558774768519
  step_length: 0.40000000000000013
  step_height: 0.10000000000000001
  step_duration: 1.3333405350986236
  speed: 0.299998379611562
  max_abs_torque: 116.11549612202859
  min_normal_force_mg: 1.1183652187822808
  max_friction_ratio: 0.35076534777287782
  swing_clearance_mid: 0.22680819700878441
  cost_of_transport: 0.7312323751900881
  torque_cost: 8928.069531895082
  zero_dynamics_eigenvalue: 0.54204975203034067
  impact_friction_ratio: 0.14609234896916481
  liftoff_velocity: 0.11146826024422177
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8928.06
  max_constraint_violation: 9.20318e-06
  feasible: true
  evaluations: 3973
  seconds: 0.639434
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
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
  constraint.periodicity: 2.29783e-07
  constraint.eigenvalue: -0.35795
  constraint.phase_velocity: -0.888394
  constraint.torque_q31: -0.82328
  constraint.torque_q32: -0.742348
  constraint.torque_q41: -0.400764
  constraint.torque_q42: -0.963901
  constraint.normal_force: -0.918365
  constraint.friction+: -0.390853
  constraint.friction-: -0.277258
  constraint.torso: -9.87393e-08
  constraint.reach: -1.1911e-06
  constraint.clearance: -5.6702e-08
  constraint.corner_current_back: -2.49373
  constraint.corner_target_near: -1.74634
  constraint.clearance_mid: -3.53616
  constraint.swing_descent: -20.9141
  constraint.impact_friction+: -0.35019
  constraint.impact_friction-: -0.639306
  constraint.liftoff: -0.192737
  constraint.speed_min: 9.20318e-06
