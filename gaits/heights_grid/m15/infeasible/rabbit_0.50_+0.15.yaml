format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47386770813322082
  theta_minus: 0.2262078634681936
bezier:
  degree: 5
  coefficients:
    q31: [-1.3137232414243303, -2.0241259498128734, -0.55680960257007128, -0.12441845074063433, 0.17572918733153636, -0.20847566051915567]
    q32: [-0.20847566051915567, -0.87687828672231027, 1.4259111514961067, -1.4766850275699437, -1.4999999999849547, -1.3137232414243303]
    q41: [0.98946400861693506, 1.3261368400617297, 3.0564144964939647e-13, 0.18000000000266705, 1.8633150578040159e-13, 0.17911999000941481]
    q42: [0.17911999000941481, 0.44720260454607985, 1.7999999999999796, 1.61033361056965, 1.7800385835899859, 0.98946400861693506]
properties:
  dtheta_plus: 0
  step_length: 0.5
  step_height: 0.14999999999999999
  step_duration: 700075.57160141703
  speed: 7.1420860873098908e-07
  max_abs_torque: 60.540546252846923
  min_normal_force_mg: 1.0964031591055314
  max_friction_ratio: 0.28275873933997153
  swing_clearance_mid: 0.27951955436172676
  cost_of_transport: 0.5871682535270768
  torque_cost: 2641433391.240499
  zero_dynamics_eigenvalue: 0.45302942109004035
  impact_friction_ratio: 0.055645476761547019
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13215.5
  max_constraint_violation: 0.550686
  feasible: false
  evaluations: 2454
  seconds: 0.428335
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -0.550686
  constraint.eigenvalue: -0.446971
  constraint.phase_velocity: -2.70317
  constraint.torque_q31: -0.15996
  constraint.torque_q32: -0.613985
  constraint.torque_q41: -0.173688
  constraint.torque_q42: -0.943517
  constraint.normal_force: -0.602751
  constraint.friction+: -0.158597
  constraint.friction-: -0.0119656
  constraint.torso: 0.0129517
  constraint.reach: -0.4
  constraint.clearance: 0.102142
  constraint.corner_current_back: -4.19214
  constraint.corner_target_near: -0.90658
  constraint.clearance_mid: -4.59039
  constraint.swing_descent: -15.9529
  constraint.impact_friction+: -0.554787
  constraint.impact_friction-: -0.443668
  constraint.liftoff: -0.124327
  constraint.speed_min: -0.468732
