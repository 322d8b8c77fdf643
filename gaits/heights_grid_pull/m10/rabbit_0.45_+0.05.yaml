format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33076348636880964
  theta_minus: 0.25493238523530193
bezier:
  degree: 5
  coefficients:
    q31: [-0.88888193772059654, -0.98484046923469382, -0.58353770662245064, 0.61061352984747919, -0.069057160138137869, -0.047399270886372691]
    q32: [-0.047399270886372691, -0.25993326347912199, -0.48030176147118103, -1.3574692802200006, -1.4999999999999989, -0.88888193772059654]
    q41: [0.59423588982379794, 0.58402371607504988, 0, 3.3988917985949814e-16, 9.9989116486698846e-17, 0.082662299363573485]
    q42: [0.082662299363573485, 0.2639375474641259, 1.8, 1.7999999999999978, 1.5724137351635077, 0.59423588982379794]
properties:
  dtheta_plus: 0.70786302964750825
  step_length: 0.44999999999999996
  step_height: 0.050000000000000003
  step_duration: 1.2729200959112104
  speed: 0.35351786922483208
  max_abs_torque: 51.439896971846636
  min_normal_force_mg: 0.84465695601325219
  max_friction_ratio: 0.42258984258273141
  swing_clearance_mid: 0.19640274907467775
  cost_of_transport: 0.32916850442387613
  torque_cost: 1979.4542921550581
  zero_dynamics_eigenvalue: 0.54568181639195168
  impact_friction_ratio: 0.059870112739350868
  liftoff_velocity: 0.31751852477463505
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1979.45
  max_constraint_violation: 2.87433e-06
  feasible: true
  evaluations: 870
  seconds: 0.210632
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -2.87433e-06
  constraint.eigenvalue: -0.354318
  constraint.phase_velocity: -1.29272
  constraint.torque_q31: -0.883201
  constraint.torque_q32: -0.965726
  constraint.torque_q41: -0.917758
  constraint.torque_q42: -0.990216
  constraint.normal_force: -0.644656
  constraint.friction+: -0.0653842
  constraint.friction-: -0.351439
  constraint.torso: -0.404222
  constraint.contact_pull: -0.21984
  constraint.reach: -0.325185
  constraint.clearance: -1.59132e-08
  constraint.corner_current_back: -3.32164
  constraint.corner_target_near: -2.71016
  constraint.clearance_mid: -2.92805
  constraint.swing_descent: -14.1139
  constraint.touchdown_forward: 5.58792e-07
  constraint.impact_friction+: -0.558869
  constraint.impact_friction-: -0.439343
  constraint.liftoff: -0.298009
  constraint.speed_min: -0.178429
