format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53018804314663759
  theta_minus: 0.27374510896203141
bezier:
  degree: 5
  coefficients:
    q31: [-1.3393437040305916, -2.2905514823116793, -0.68638290397422308, 0.094644338699148983, 0.027334257369793329, 0.025418061329393782]
    q32: [0.025418061329393782, -0.038595409722508578, 0.95404545075109581, -1.4999999999988054, -1.4999999999893645, -1.3393437040305916]
    q41: [1.2000012, 1.3942604814129378, 4.0077613804776824e-12, 0.54273244380527519, 1.7999999999848793, 0.078343973497367228]
    q42: [0.078343973497367228, -1.5582965437538827, 1.7999999999992891, 1.7730357170193756, 1.0718261036244094, 1.2000012]
properties:
  dtheta_plus: 0.18907163895628112
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 783835.01279905287
  speed: 7.0167827542682155e-07
  max_abs_torque: 109.63487481504126
  min_normal_force_mg: 0.89860812758963193
  max_friction_ratio: 0.6218124039804056
  swing_clearance_mid: 0.06981938176865865
  cost_of_transport: 1.4703379870175708
  torque_cost: 11352918784.829149
  zero_dynamics_eigenvalue: 0.53251956549142287
  impact_friction_ratio: 0.49966121258579649
  liftoff_velocity: 0.023273838771823121
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 24540.4
  max_constraint_violation: 0.431872
  feasible: false
  evaluations: 2841
  seconds: 0.774511
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.2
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
  constraint.periodicity: -0.431872
  constraint.eigenvalue: -0.36748
  constraint.phase_velocity: 0.0909749
  constraint.torque_q31: 0.0671807
  constraint.torque_q32: -0.634534
  constraint.torque_q41: -0.455957
  constraint.torque_q42: -0.969611
  constraint.normal_force: -0.261579
  constraint.friction+: 0.0030218
  constraint.friction-: -0.061733
  constraint.torso: 0.0690129
  constraint.clearance: 0.0723789
  constraint.corner_current_back: -1.33503
  constraint.corner_target_near: -1.73735
  constraint.clearance_mid: -0.396388
  constraint.swing_descent: -23.915
  constraint.impact_friction+: -0.000303062
  constraint.impact_friction-: -0.894245
  constraint.liftoff: -0.128419
  constraint.speed_min: -0.140309
