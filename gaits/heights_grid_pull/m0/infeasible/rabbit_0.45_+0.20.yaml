format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55896002070271322
  theta_minus: 0.097394033261470503
bezier:
  degree: 5
  coefficients:
    q31: [-1.331152180008714, -2.2558723012271815, -0.41097157876580731, 0.35864161775426645, 0.4458163998259207, -0.22485278607115164]
    q32: [-0.22485278607115164, -1.191200890779567, 1.123926509260111, -1.4999785174336995, -1.5, -1.331152180008714]
    q41: [1.0000352920120648, 1.1141575490732358, 0, 4.9510142687003711e-10, 6.3311933473642057e-10, 0.1001446120653075]
    q42: [0.1001446120653075, 0.25505485283095075, 1.7999999999839691, 1.7999999997962883, 1.8, 1.0000352920120648]
properties:
  dtheta_plus: 0
  step_length: 0.4499999999999999
  step_height: 0.20000000000000001
  step_duration: 656354.05396418588
  speed: 6.8560557717611695e-07
  max_abs_torque: 159.8250217855487
  min_normal_force_mg: 0.297761977206701
  max_friction_ratio: 1.986403004939792
  swing_clearance_mid: 0.19207527996190757
  cost_of_transport: 1.6579951385718028
  torque_cost: 10792777985.750229
  zero_dynamics_eigenvalue: 0.46761967243999258
  impact_friction_ratio: 0.043428001511657856
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.02723e+10
  max_constraint_violation: 235.22
  feasible: false
  evaluations: 762
  seconds: 0.187387
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -1.06068
  constraint.eigenvalue: -0.43238
  constraint.phase_velocity: 235.22
  constraint.torque_q31: 0.131445
  constraint.torque_q32: -0.550087
  constraint.torque_q41: -0.677718
  constraint.torque_q42: -0.982082
  constraint.normal_force: -0.100753
  constraint.friction+: -0.369052
  constraint.friction-: 0.509564
  constraint.torso: 0.0350919
  constraint.contact_pull: -0.300753
  constraint.reach: -0.0116847
  constraint.clearance: 0.212462
  constraint.corner_current_back: -4.42368
  constraint.corner_target_near: -2.8792
  constraint.clearance_mid: -2.84151
  constraint.swing_descent: -24.606
  constraint.touchdown_forward: -9.47634
  constraint.impact_friction+: -0.456142
  constraint.impact_friction-: -0.542916
  constraint.liftoff: -0.258888
  constraint.speed_min: 0.999997
