format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51045179776172545
  theta_minus: 0.42361742214972242
bezier:
  degree: 5
  coefficients:
    q31: [-1.3471288210281727, -2.3762476120594447, -0.56397307639801719, 0.34626359956331632, 0.4612725528268935, 0.093425072349231919]
    q32: [0.093425072349231919, -0.46553476876013489, 1.4999997028003784, -1.4999999720145545, -1.4030176220740325, -1.3471288210281727]
    q41: [1.2000012, 1.6513707914551039, 2.4346224036195805e-07, 1.5963677822367586, 0.57668302645090275, 0.18703185306808642]
    q42: [0.18703185306808642, -0.28320486322166172, 1.799999999951355, 1.8, 1.7871045157371381, 1.2000012]
properties:
  dtheta_plus: 0.66906863745923673
  step_length: 0.64999999999999991
  step_height: 0.14999999999999999
  step_duration: 535533.86219044856
  speed: 1.2137421102399767e-06
  max_abs_torque: 120.7050143708088
  min_normal_force_mg: 0.71909846393899757
  max_friction_ratio: 0.70441400310034075
  swing_clearance_mid: 0.13556242952054759
  cost_of_transport: 1.1104706849807444
  torque_cost: 8125421544.5517282
  zero_dynamics_eigenvalue: 0.40602465422237904
  impact_friction_ratio: 0.12832632350169704
  liftoff_velocity: 0.069949771137477856
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17755.5
  max_constraint_violation: 0.119141
  feasible: false
  evaluations: 1921
  seconds: 0.530681
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -0.119141
  constraint.eigenvalue: -0.493975
  constraint.phase_velocity: 0.0346905
  constraint.torque_q31: -0.0635721
  constraint.torque_q32: -0.686413
  constraint.torque_q41: -0.432875
  constraint.torque_q42: -0.968526
  constraint.normal_force: -0.491903
  constraint.friction+: 0.0405174
  constraint.friction-: 0.105428
  constraint.torso: 0.0324258
  constraint.contact_pull: 0.0922071
  constraint.reach: -0.000177139
  constraint.clearance: 0.00486071
  constraint.corner_current_back: -2.45228
  constraint.corner_target_near: -3.25292
  constraint.clearance_mid: -1.71125
  constraint.swing_descent: -16.5953
  constraint.touchdown_forward: -4.73457
  constraint.impact_friction+: -0.368651
  constraint.impact_friction-: -0.623216
  constraint.liftoff: -0.0831916
  constraint.speed_min: -0.36092
