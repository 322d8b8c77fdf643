format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57966491133589915
  theta_minus: 0.078309751055580953
bezier:
  degree: 5
  coefficients:
    q31: [-1.3777536689762577, -2.2532291393320536, -0.87632859054392986, 0.6084353650292369, 0.21335055929769586, -0.34952771057464088]
    q32: [-0.34952771057464088, -1.2698942674900355, 0.66044698781605149, -1.495852789455157, -1.499999999998828, -1.3777536689762577]
    q41: [0.96841211829938478, 1.2124242210414657, 0, 0, 0, 0.22790952627911129]
    q42: [0.22790952627911129, 0.55517751615254918, 1.8, 1.8, 1.8, 0.96841211829938478]
properties:
  dtheta_plus: 0
  step_length: 0.45000000000000001
  step_height: 0.20000000000000001
  step_duration: 657974.66239147808
  speed: 6.8391691309879271e-07
  max_abs_torque: 204.35718206262862
  min_normal_force_mg: 0.17061780210564226
  max_friction_ratio: 4.4173492207935894
  swing_clearance_mid: 0.19648415748421971
  cost_of_transport: 1.9463400918761071
  torque_cost: 16037781304.811602
  zero_dynamics_eigenvalue: 0.44185430450012919
  impact_friction_ratio: 0.11797272681059122
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.52025e+10
  max_constraint_violation: 360.333
  feasible: false
  evaluations: 993
  seconds: 0.187216
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -1.08575
  constraint.eigenvalue: -0.458146
  constraint.phase_velocity: 360.333
  constraint.torque_q31: 0.75021
  constraint.torque_q32: -0.301583
  constraint.torque_q41: -0.540134
  constraint.torque_q42: -0.971774
  constraint.normal_force: 0.0111047
  constraint.friction+: -0.413503
  constraint.friction-: 0.714177
  constraint.torso: 0.116876
  constraint.reach: -0.4
  constraint.clearance: 0.226547
  constraint.corner_current_back: -4.55342
  constraint.corner_target_near: -1.83331
  constraint.clearance_mid: -2.92968
  constraint.swing_descent: -18.7089
  constraint.impact_friction+: -0.613717
  constraint.impact_friction-: -0.379396
  constraint.liftoff: -0.198151
  constraint.speed_min: 0.999997
