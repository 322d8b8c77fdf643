format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38298983565912981
  theta_minus: 0.26053555816015245
bezier:
  degree: 5
  coefficients:
    q31: [-1.2842280111296061, -1.9741298756171766, -0.89388342897749606, -0.27761527971765293, 0.32515995448139978, -0.20625491142918057]
    q32: [-0.20625491142918057, -0.94144085830983815, 1.4999999999980538, -1.3003633832051529, -1.4936448185101476, -1.2842280111296061]
    q41: [1.2000012, 1.5041624037399073, 1.1865390025700848e-12, 1.7999999999672134, 7.3137921319825491e-12, 0.33110578823771342]
    q42: [0.33110578823771342, 0.74336026400513078, 1.7999999999994893, 1.7999999999985854, 1.799999999998992, 1.2000012]
properties:
  dtheta_plus: 0.44687571143259486
  step_length: 0.4499999999999999
  step_height: 0.14999999999999999
  step_duration: 429017.74237928388
  speed: 1.0489076687233279e-06
  max_abs_torque: 115.8506774782103
  min_normal_force_mg: 0.61845829903054395
  max_friction_ratio: 0.40062540849609501
  swing_clearance_mid: 0.2634191557940212
  cost_of_transport: 0.95694660014400867
  torque_cost: 4104796602.378912
  zero_dynamics_eigenvalue: 0.41869633427203234
  impact_friction_ratio: 0.25118909781959364
  liftoff_velocity: 0.077207811641294768
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15904.9
  max_constraint_violation: 0.211291
  feasible: false
  evaluations: 4285
  seconds: 1.15812
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -0.211291
  constraint.eigenvalue: -0.481304
  constraint.phase_velocity: -2.42
  constraint.torque_q31: -0.405426
  constraint.torque_q32: -0.62672
  constraint.torque_q41: -0.0587471
  constraint.torque_q42: -0.949077
  constraint.normal_force: -0.330018
  constraint.friction+: -0.0623899
  constraint.friction-: -0.0358961
  constraint.torso: 0.0326787
  constraint.contact_pull: -0.0355309
  constraint.reach: -0.0160186
  constraint.clearance: 0.0312362
  constraint.corner_current_back: -3.77777
  constraint.corner_target_near: -2.14319
  constraint.clearance_mid: -4.26838
  constraint.swing_descent: -20.1822
  constraint.touchdown_forward: -8.10114
  constraint.impact_friction+: -0.241314
  constraint.impact_friction-: -0.728556
  constraint.liftoff: -0.135755
  constraint.speed_min: -0.224729
