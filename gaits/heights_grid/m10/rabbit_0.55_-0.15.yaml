format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15144757281822183
  theta_minus: 0.59168535515812182
bezier:
  degree: 5
  coefficients:
    q31: [-0.121575496414265, 0.098564123972025144, 0.097508196257534582, 0.32372265249331772, 0.34690811892082385, 0.41162287472705511]
    q32: [0.41162287472705511, 0.30370003411219554, -0.32013229930988352, -0.59714520874804966, -0.44820985070862945, -0.121575496414265]
    q41: [0.12830388017623637, -0.045602723810840518, 2.8839626179253404e-17, 9.8610780326408724e-17, 0.31725123388540349, 0.54817299384628349]
    q42: [0.54817299384628349, 0.93729287263983196, 1.8, 1.8, 1.1757709790381747, 0.12830388017623637]
properties:
  dtheta_plus: 1.1451924615767914
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.59970126560791626
  speed: 0.91712329378272339
  max_abs_torque: 30.030886187526598
  min_normal_force_mg: 0.19819129787992767
  max_friction_ratio: 0.38093972328727543
  swing_clearance_mid: 0.2390056500721035
  cost_of_transport: 0.18699397294501779
  torque_cost: 119.22100096592466
  zero_dynamics_eigenvalue: 0.32087671174321974
  impact_friction_ratio: 0.25319300811892931
  liftoff_velocity: 0.77918318600956527
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 119.221
  max_constraint_violation: 9.54623e-06
  feasible: true
  evaluations: 580
  seconds: 0.093714
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -9.54623e-06
  constraint.eigenvalue: -0.579123
  constraint.phase_velocity: -18.4764
  constraint.torque_q31: -0.99741
  constraint.torque_q32: -0.995323
  constraint.torque_q41: -0.994422
  constraint.torque_q42: -0.959917
  constraint.normal_force: 6.52192e-06
  constraint.friction+: -0.0335277
  constraint.friction-: -0.142333
  constraint.torso: -0.843293
  constraint.reach: -0.4
  constraint.clearance: -4.70433e-07
  constraint.corner_previous_front: -0.106344
  constraint.corner_current_front: -3.61678
  constraint.clearance_mid: -3.78011
  constraint.swing_descent: -4.6253
  constraint.impact_friction+: -0.730153
  constraint.impact_friction-: -0.239257
  constraint.liftoff: -0.309589
  constraint.speed_min: -2.0571
