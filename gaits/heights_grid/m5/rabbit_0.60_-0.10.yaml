format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22541785457859276
  theta_minus: 0.5569977761005801
bezier:
  degree: 5
  coefficients:
    q31: [-0.272484827226811, -0.054377662592306447, 0.10644073630033433, 0.1931613244620112, 0.38068951289880604, 0.51678564819943074]
    q32: [0.51678564819943074, 0.42525318689450253, -0.063694574542219717, -0.7352948202522368, -0.64845637404725298, -0.272484827226811]
    q41: [0.16089731046422637, 0.0024943063692508816, 1.2787857575023145e-16, 0, 4.7962963632031225e-15, 0.14718762097008861]
    q42: [0.14718762097008861, 0.52063253720243852, 1.7999999999999452, 1.8, 1.2467834549682721, 0.16089731046422637]
properties:
  dtheta_plus: 1.25803491233544
  step_length: 0.59999999999999987
  step_height: -0.10000000000000001
  step_duration: 0.67740560189241916
  speed: 0.88573226782273895
  max_abs_torque: 21.302676480995689
  min_normal_force_mg: 0.32655775814706939
  max_friction_ratio: 0.50002637164219721
  swing_clearance_mid: 0.23717468830027108
  cost_of_transport: 0.14603871651844999
  torque_cost: 96.024127419287495
  zero_dynamics_eigenvalue: 0.39623510822348618
  impact_friction_ratio: 0.36383726190513294
  liftoff_velocity: 0.72144412040578743
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 96.0242
  max_constraint_violation: 8.65252e-06
  feasible: true
  evaluations: 579
  seconds: 0.0933168
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 7.67403e-07
  constraint.eigenvalue: -0.503765
  constraint.phase_velocity: -16.5709
  constraint.torque_q31: -0.995006
  constraint.torque_q32: -0.994669
  constraint.torque_q41: -0.999079
  constraint.torque_q42: -0.979831
  constraint.normal_force: -0.126558
  constraint.friction+: 8.65252e-06
  constraint.friction-: -0.322869
  constraint.torso: -0.944364
  constraint.reach: -0.4
  constraint.clearance: 9.62015e-07
  constraint.corner_previous_front: -0.361714
  constraint.corner_current_front: -3.40028
  constraint.clearance_mid: -3.74349
  constraint.swing_descent: -3.11888
  constraint.impact_friction+: -0.811776
  constraint.impact_friction-: -0.127957
  constraint.liftoff: -0.310546
  constraint.speed_min: -1.95244
