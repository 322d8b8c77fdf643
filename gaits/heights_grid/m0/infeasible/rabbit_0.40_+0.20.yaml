format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55737354499522074
  theta_minus: 0.045676808525733081
bezier:
  degree: 5
  coefficients:
    q31: [-1.2258362772998557, -2.0435827643590669, -0.47134123059193128, 0.75706613558628599, 0.29430047572415596, -0.28190874816043765]
    q32: [-0.28190874816043765, -1.2213602466455824, 0.60700311939321816, -1.4965756732989894, -1.4999999999435139, -1.2258362772998557]
    q41: [1.068923704219215, 1.3553373055649833, 8.0540175223520194e-12, 0.00037843742223381125, 0, 0.38716935298228639]
    q42: [0.38716935298228639, 0.92999890840136368, 1.7999999999789875, 1.7999999999902554, 1.8, 1.068923704219215]
properties:
  dtheta_plus: 0
  step_length: 0.39999999999999991
  step_height: 0.20000000000000001
  step_duration: 603050.35352095379
  speed: 6.6329452866509495e-07
  max_abs_torque: 241.69323777873615
  min_normal_force_mg: -0.20892452158476726
  max_friction_ratio: 2065.9795431661023
  swing_clearance_mid: 0.2124364959226871
  cost_of_transport: 2.4353855522226797
  torque_cost: 21566283900.118706
  zero_dynamics_eigenvalue: 0.41339662708277014
  impact_friction_ratio: 0.027377838791839526
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.10733e+10
  max_constraint_violation: 350.719
  feasible: false
  evaluations: 1178
  seconds: 0.217646
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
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
  constraint.periodicity: -1.19513
  constraint.eigenvalue: -0.486603
  constraint.phase_velocity: 350.719
  constraint.torque_q31: 1.5421
  constraint.torque_q32: -0.0800504
  constraint.torque_q41: -0.439461
  constraint.torque_q42: -0.967712
  constraint.normal_force: 0.401087
  constraint.friction+: -0.305484
  constraint.friction-: 0.913931
  constraint.torso: -0.298123
  constraint.reach: 4.45322e-09
  constraint.clearance: 0.204782
  constraint.corner_current_back: -4.66084
  constraint.corner_target_near: -3.4622
  constraint.clearance_mid: -3.24873
  constraint.swing_descent: -24.7423
  constraint.impact_friction+: -0.472445
  constraint.impact_friction-: -0.52718
  constraint.liftoff: -0.230303
  constraint.speed_min: 0.999997
