format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53739994223568088
  theta_minus: 0.26960952835470453
bezier:
  degree: 5
  coefficients:
    q31: [-1.3924884143200553, -2.533725204437288, -0.27587457332983795, -0.7789971795376287, 0.6623720097176321, -0.086115251203553456]
    q32: [-0.086115251203553456, -1.1634600034387115, 1.4999999998908864, -1.5, -1.499999999978086, -1.3924884143200553]
    q41: [1.2000012, 1.5824729591532098, 6.8274249101496487e-11, 1.7999999999861163, 3.929676029024165e-11, 0.20127381494776708]
    q42: [0.20127381494776708, 0.47631266608248624, 1.7999999999816672, 1.7999999999986285, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.21907978140050066
  step_length: 0.54999999999999971
  step_height: 0.20000000000000001
  step_duration: 770694.26572763512
  speed: 7.1364226316220028e-07
  max_abs_torque: 81.129995919135524
  min_normal_force_mg: 0.75976226572043626
  max_friction_ratio: 0.52875477981158969
  swing_clearance_mid: 0.19045728119766195
  cost_of_transport: 0.87770168734662368
  torque_cost: 5771082387.8240929
  zero_dynamics_eigenvalue: 0.38672444725674732
  impact_friction_ratio: 0.16399358292359079
  liftoff_velocity: 0.037156870757515552
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 16697.4
  max_constraint_violation: 0.544706
  feasible: false
  evaluations: 1069
  seconds: 0.325029
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.544706
  constraint.eigenvalue: -0.513276
  constraint.phase_velocity: 0.000105879
  constraint.torque_q31: 0.00303792
  constraint.torque_q32: -0.583201
  constraint.torque_q41: -0.468534
  constraint.torque_q42: -0.975229
  constraint.normal_force: -0.386277
  constraint.friction+: 0.108858
  constraint.friction-: 0.0197818
  constraint.torso: 0.0895247
  constraint.contact_pull: 0.264694
  constraint.reach: 2.2077e-07
  constraint.clearance: 0.144168
  constraint.corner_current_back: -3.50447
  constraint.corner_target_near: -2.53104
  constraint.clearance_mid: -2.80915
  constraint.swing_descent: -21.7314
  constraint.touchdown_forward: -9.83785
  constraint.impact_friction+: -0.331577
  constraint.impact_friction-: -0.655241
  constraint.liftoff: -0.129936
  constraint.speed_min: -0.195531
