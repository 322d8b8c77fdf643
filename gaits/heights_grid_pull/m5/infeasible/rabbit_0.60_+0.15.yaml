format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51431610515178516
  theta_minus: 0.32735480732202948
bezier:
  degree: 5
  coefficients:
    q31: [-1.4691111699591453, -2.1981350706569867, -0.2080787317810073, 0.0015387312503457689, 0.12277611585632811, -0.15306799571611368]
    q32: [-0.15306799571611368, -0.65766632491220456, 1.5, -1.5, -1.4999999950728737, -1.4691111699591453]
    q41: [1.0253278139152699, 1.5553763607075624, 1.5645314366957708e-09, 2.0056515070021443e-09, 9.1156978703925606e-09, 0.076583290376836297]
    q42: [0.076583290376836297, 0.21486528851208803, 1.8, 1.8, 1.3754230666467304, 1.0253278139152699]
properties:
  dtheta_plus: 0.48866176215807516
  step_length: 0.60000000000000009
  step_height: 0.14999999999999999
  step_duration: 691573.45014474995
  speed: 8.6758680495096649e-07
  max_abs_torque: 72.152221480270256
  min_normal_force_mg: 0.75415594834577737
  max_friction_ratio: 0.39932957257533486
  swing_clearance_mid: 0.26067581045981836
  cost_of_transport: 0.54558251305475813
  torque_cost: 1641703405.4520407
  zero_dynamics_eigenvalue: 0.37241632653105633
  impact_friction_ratio: 0.031309544972565544
  liftoff_velocity: 0.057479468267013917
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8.37463e+08
  max_constraint_violation: 16.708
  feasible: false
  evaluations: 1292
  seconds: 0.346215
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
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
  constraint.periodicity: -0.398135
  constraint.eigenvalue: -0.527584
  constraint.phase_velocity: 16.708
  constraint.torque_q31: -0.752802
  constraint.torque_q32: -0.734673
  constraint.torque_q41: -0.4188
  constraint.torque_q42: -0.960942
  constraint.normal_force: -0.558787
  constraint.friction+: -0.271437
  constraint.friction-: 7.56038e-05
  constraint.torso: 0.038038
  constraint.contact_pull: -0.278496
  constraint.reach: -0.4
  constraint.clearance: 0.0997329
  constraint.corner_current_back: -3.87258
  constraint.corner_target_near: -0.819591
  constraint.clearance_mid: -4.21352
  constraint.swing_descent: -10.5213
  constraint.touchdown_forward: 0.117468
  constraint.impact_friction+: -0.531049
  constraint.impact_friction-: -0.468461
  constraint.liftoff: -0.0837626
  constraint.speed_min: 0.999995
