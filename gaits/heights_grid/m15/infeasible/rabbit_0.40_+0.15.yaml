format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36600766940731799
  theta_minus: 0.21039344825755329
bezier:
  degree: 5
  coefficients:
    q31: [-1.2285184733512584, -1.9588461775594088, -0.89931679548645393, 0.43373721885070893, 0.2971374545933303, -0.25358816586887778]
    q32: [-0.25358816586887778, -1.0656758839004499, 1.5, -1.0368933998173835, -1.5, -1.2285184733512584]
    q41: [1.2000012, 1.5365938357227911, 0, 0, 0, 0.40294282036498114]
    q42: [0.40294282036498114, 0.93856390008685131, 1.8, 1.8, 1.7999999978181442, 1.2000012]
properties:
  dtheta_plus: 0.29096890371246409
  step_length: 0.39999999999999997
  step_height: 0.14999999999999999
  step_duration: 466885.44267625449
  speed: 8.5674121194942905e-07
  max_abs_torque: 112.0379792014872
  min_normal_force_mg: 1.0902941326164433
  max_friction_ratio: 0.29109936898739303
  swing_clearance_mid: 0.37360312666907608
  cost_of_transport: 1.0730018648100987
  torque_cost: 2835864114.4207311
  zero_dynamics_eigenvalue: 0.44731232022215722
  impact_friction_ratio: 0.29714512729872045
  liftoff_velocity: 0.050379409664321986
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 21460.4
  max_constraint_violation: 0.315258
  feasible: false
  evaluations: 1380
  seconds: 0.262096
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -0.315258
  constraint.eigenvalue: -0.452688
  constraint.phase_velocity: -0.542798
  constraint.torque_q31: 0.0105872
  constraint.torque_q32: -0.603718
  constraint.torque_q41: 0.00499065
  constraint.torque_q42: -0.967166
  constraint.normal_force: -0.429799
  constraint.friction+: 0.000774924
  constraint.friction-: -0.102422
  constraint.torso: 0.00493667
  constraint.reach: 8.38874e-07
  constraint.clearance: 0.0531225
  constraint.corner_current_back: -4.94283
  constraint.corner_target_near: -2.08715
  constraint.clearance_mid: -6.47206
  constraint.swing_descent: -23.2872
  constraint.impact_friction+: -0.194452
  constraint.impact_friction-: -0.764124
  constraint.liftoff: -0.126831
  constraint.speed_min: 0.00477134
