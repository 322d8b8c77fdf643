format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38742150450418122
  theta_minus: 0.25756728490467717
bezier:
  degree: 5
  coefficients:
    q31: [-1.2387073572794973, -2.0401255559521703, -0.9298220231062414, 0.25891177370126423, 0.39112366856156333, -0.17210821797312773]
    q32: [-0.17210821797312773, -1.0090119538423419, 1.5, -0.88907256604095486, -1.5, -1.2387073572794973]
    q41: [1.2000012, 1.5678045173270747, 1.4764759705652997e-10, 0.74254039090868296, 0, 0.35678050020497737]
    q42: [0.35678050020497737, 0.83615280924768265, 1.8, 1.7999999999568923, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.37213709585875093
  step_length: 0.44999999999999984
  step_height: 0.14999999999999999
  step_duration: 448267.96811228892
  speed: 1.0038638314823268e-06
  max_abs_torque: 130.56357705524724
  min_normal_force_mg: 1.0683099046982718
  max_friction_ratio: 0.32540801081019827
  swing_clearance_mid: 0.3529398588017823
  cost_of_transport: 1.1202884752701141
  torque_cost: 4110485738.1595917
  zero_dynamics_eigenvalue: 0.44447494386778358
  impact_friction_ratio: 0.2836024728893522
  liftoff_velocity: 0.052239182947311891
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 24215.3
  max_constraint_violation: 0.187794
  feasible: false
  evaluations: 1310
  seconds: 0.273173
  nlopt_status: "stopped: nlopt roundoff-limited"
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
  constraint.periodicity: -0.187794
  constraint.eigenvalue: -0.455525
  constraint.phase_velocity: 0.177662
  constraint.torque_q31: 0.0602989
  constraint.torque_q32: -0.704752
  constraint.torque_q41: 2.66661e-05
  constraint.torque_q42: -0.975045
  constraint.normal_force: -0.696437
  constraint.friction+: -0.290465
  constraint.friction-: 0.0203905
  constraint.torso: 0.035123
  constraint.contact_pull: 0.0799525
  constraint.reach: 0.000596635
  constraint.clearance: 0.035832
  constraint.corner_current_back: -4.66687
  constraint.corner_target_near: -2.12216
  constraint.clearance_mid: -6.0588
  constraint.swing_descent: -21.8183
  constraint.touchdown_forward: -11.4349
  constraint.impact_friction+: -0.208187
  constraint.impact_friction-: -0.753872
  constraint.liftoff: -0.103288
  constraint.speed_min: 0.0698108
