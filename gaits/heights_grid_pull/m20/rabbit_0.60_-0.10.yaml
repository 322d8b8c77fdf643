format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27707707733286274
  theta_minus: 0.51756881687683609
bezier:
  degree: 5
  coefficients:
    q31: [-0.13239072534260315, -0.018975289192539407, -0.13890847972943224, 0.4243455827762696, 0.23162631910488377, 0.39101070548479816]
    q32: [0.39101070548479816, 0.42545196770579669, -0.71808771436636176, -0.95873044175659783, -0.29086219548644154, -0.13239072534260315]
    q41: [0.0033723523892460754, -0.038588967452601361, 0, 8.1696493198799778e-21, 0.49610647152782006, 0.54586127915384108]
    q42: [0.54586127915384108, 0.5669567745302081, 1.7997674748695176, 1.7997870969246925, 0, 0.0033723523892460754]
properties:
  dtheta_plus: 0.98971853391913533
  step_length: 0.59999999999999998
  step_height: -0.10000000000000001
  step_duration: 1.4945047286786566
  speed: 0.40147079396027124
  max_abs_torque: 64.016219243427429
  min_normal_force_mg: 1.1586643044986615
  max_friction_ratio: 0.49531153174448544
  swing_clearance_mid: 0.14158037446451566
  cost_of_transport: 0.24745096634670935
  torque_cost: 1792.5140831642409
  zero_dynamics_eigenvalue: 0.46543922060852122
  impact_friction_ratio: 0.2679379848836958
  liftoff_velocity: 0.49368955381515434
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1792.51
  max_constraint_violation: 1.79748e-06
  feasible: true
  evaluations: 3724
  seconds: 0.630156
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -1.0811e-06
  constraint.eigenvalue: -0.434561
  constraint.phase_velocity: -6.14781e-05
  constraint.torque_q31: -0.886375
  constraint.torque_q32: -0.971157
  constraint.torque_q41: -0.819155
  constraint.torque_q42: -0.971299
  constraint.normal_force: -0.959008
  constraint.friction+: -0.00658679
  constraint.friction-: -0.440102
  constraint.torso: -0.756046
  constraint.contact_pull: 1.79748e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0266826
  constraint.corner_previous_front: -7.74852e-12
  constraint.corner_current_front: -2.52824
  constraint.clearance_mid: -1.83161
  constraint.swing_descent: -4.9613
  constraint.touchdown_forward: -5.08735e-12
  constraint.impact_friction+: -0.741773
  constraint.impact_friction-: -0.224155
  constraint.liftoff: -0.268548
  constraint.speed_min: -0.338251
