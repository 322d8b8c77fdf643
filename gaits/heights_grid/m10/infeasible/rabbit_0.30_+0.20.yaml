format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52042868639977835
  theta_minus: -0.036626776077572087
bezier:
  degree: 5
  coefficients:
    q31: [-1.2768202314451238, -2.0235200010452914, -0.57007406843748987, 0.061654636974892325, 0.067404517530637101, -0.45175324985972443]
    q32: [-0.45175324985972443, -1.3463001180798466, -0.35143328711449673, -1.0628523934473229, -1.4999999999986955, -1.2768202314451238]
    q41: [1.2000012, 1.6397337742499289, 0, 0, 0, 0.51747105747361377]
    q42: [0.51747105747361377, 1.3201104909012273, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999971
  step_height: 0.20000000000000001
  step_duration: 483801.91032220615
  speed: 6.2008849820415833e-07
  max_abs_torque: 97.470098437823879
  min_normal_force_mg: -0.14075486113721392
  max_friction_ratio: 107.84566535218464
  swing_clearance_mid: 0.22202036736165959
  cost_of_transport: 1.4980085599082895
  torque_cost: 6009481613.4087009
  zero_dynamics_eigenvalue: 0.40896968685704627
  impact_friction_ratio: 0.053245492122810267
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.23084e+09
  max_constraint_violation: 190.794
  feasible: false
  evaluations: 828
  seconds: 0.185284
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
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
  constraint.periodicity: -1.96268
  constraint.eigenvalue: -0.49103
  constraint.phase_velocity: 190.794
  constraint.torque_q31: -0.579949
  constraint.torque_q32: -0.866924
  constraint.torque_q41: -0.61768
  constraint.torque_q42: -0.991927
  constraint.normal_force: 0.340411
  constraint.friction+: -0.0518277
  constraint.friction-: 0.292213
  constraint.torso: -0.326078
  constraint.reach: -0.4
  constraint.clearance: 0.25606
  constraint.corner_current_back: -5.05027
  constraint.corner_target_near: -1.29535
  constraint.clearance_mid: -3.44041
  constraint.swing_descent: -25.8504
  constraint.impact_friction+: -0.446123
  constraint.impact_friction-: -0.552463
  constraint.liftoff: -0.153576
  constraint.speed_min: 0.999998
