format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28641994999626358
  theta_minus: 0.45199753521805769
bezier:
  degree: 5
  coefficients:
    q31: [-0.13606223516642654, -0.26659075298555429, -0.30053301440039387, 1.0377878924831752, 0.23319430788344114, 0.23248339491609407]
    q32: [0.23248339491609407, 0.11886222378522267, -0.87182699740177128, 0.16269016911662967, -0.13330354237629768, -0.13606223516642654]
    q41: [0.027624085102415225, 0.10516852003930034, 6.15818516766088e-15, 0, 0.69246696831017973, 0.76736779536601651]
    q42: [0.76736779536601651, 0.73827115218033845, 1.7692655776621899, 0.92912598343361963, 7.5530999686391961e-14, 0.027624085102415225]
properties:
  dtheta_plus: 0.85975460801064452
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 1.4084589435848367
  speed: 0.39049771560974972
  max_abs_torque: 50.961114989674549
  min_normal_force_mg: 0.82528085617936109
  max_friction_ratio: 0.49999791163087415
  swing_clearance_mid: 0.090725406297942013
  cost_of_transport: 0.21535683621715696
  torque_cost: 1627.0786859530197
  zero_dynamics_eigenvalue: 0.56417814829602664
  impact_friction_ratio: 0.25803987363737063
  liftoff_velocity: 0.3789724126417125
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1627.08
  max_constraint_violation: 5.16061e-06
  feasible: true
  evaluations: 3622
  seconds: 0.927653
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 5.38155e-07
  constraint.eigenvalue: -0.335822
  constraint.phase_velocity: -0.400501
  constraint.torque_q31: -0.94109
  constraint.torque_q32: -0.980884
  constraint.torque_q41: -0.884982
  constraint.torque_q42: -0.986884
  constraint.normal_force: -0.62606
  constraint.friction+: -2.06939e-06
  constraint.friction-: -0.335198
  constraint.torso: -0.405798
  constraint.contact_pull: 5.16061e-06
  constraint.reach: -0.4
  constraint.clearance: 4.36573e-09
  constraint.corner_previous_front: -5.11387e-08
  constraint.corner_current_front: -1.43812
  constraint.clearance_mid: -0.814508
  constraint.swing_descent: -4.78017
  constraint.touchdown_forward: -1.88957e-09
  constraint.impact_friction+: -0.733997
  constraint.impact_friction-: -0.234286
  constraint.liftoff: -0.24838
  constraint.speed_min: -0.301645
