format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.099034080817613279
  theta_minus: 0.30815200043007779
bezier:
  degree: 5
  coefficients:
    q31: [-0.069149446450307753, 0.10594608287060532, 0.018138157433091776, 0.21031554554184179, 0.052679635464297644, -0.024189176107719576]
    q32: [-0.024189176107719576, -0.17047781322550487, -0.68155558335911903, -0.5569982493153357, -0.27883929940849078, -0.069149446450307753]
    q41: [0.12545610451307099, -0.07490728285747339, 9.0115107339445966e-18, 0.045720372774185045, 0.52337986378982904, 0.8499077263232766]
    q42: [0.8499077263232766, 1.2528319043612537, 1.8, 1.7178479036141046, 0.79187108689791563, 0.12545610451307099]
properties:
  dtheta_plus: 0.64718973162221871
  step_length: 0.29999999999999982
  step_height: -0.10000000000000001
  step_duration: 0.59636150790107012
  speed: 0.50305057590968216
  max_abs_torque: 20.46772205507386
  min_normal_force_mg: 0.19924865012322474
  max_friction_ratio: 0.23484394093320313
  swing_clearance_mid: 0.20955515273536074
  cost_of_transport: 0.21001075666192379
  torque_cost: 112.17926957627668
  zero_dynamics_eigenvalue: 0.34918614772428763
  impact_friction_ratio: 0.16836111145915761
  liftoff_velocity: 0.70239450894052391
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 112.179
  max_constraint_violation: 4.01241e-06
  feasible: true
  evaluations: 1513
  seconds: 0.24194
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: -4.01241e-06
  constraint.eigenvalue: -0.550814
  constraint.phase_velocity: -4.53108
  constraint.torque_q31: -0.999297
  constraint.torque_q32: -0.995774
  constraint.torque_q41: -0.981381
  constraint.torque_q42: -0.996418
  constraint.normal_force: 1.52458e-06
  constraint.friction+: -0.065366
  constraint.friction-: -0.134465
  constraint.torso: -0.845646
  constraint.reach: -0.4
  constraint.clearance: -2.0079e-10
  constraint.corner_previous_front: -0.304128
  constraint.corner_current_front: -2.63087
  constraint.clearance_mid: -3.1911
  constraint.swing_descent: -8.30781
  constraint.impact_friction+: -0.659085
  constraint.impact_friction-: -0.327036
  constraint.liftoff: -0.487319
  constraint.speed_min: -0.676841
