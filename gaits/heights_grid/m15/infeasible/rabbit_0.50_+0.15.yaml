format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39763653156194489
  theta_minus: 0.31151484137752511
bezier:
  degree: 5
  coefficients:
    q31: [-1.1877114626721539, -1.967059063555372, -1.0989952211893483, 1.0225995575701787, 0.63250051247739236, 0.036537410622913685]
    q32: [0.036537410622913685, -0.70294586117937041, 1.4999999999672897, -1.4999999995189521, -1.5, -1.1877114626721539]
    q41: [1.2000012, 1.4811350490907831, 6.0353806403522919e-10, 0, 0, 0.16980619928880461]
    q42: [0.16980619928880461, 0.37005984556936317, 1.8, 1.8, 1.423733997774461, 1.2000012]
properties:
  dtheta_plus: 0.51848670346014114
  step_length: 0.49999999999999994
  step_height: 0.14999999999999999
  step_duration: 343939.50531087851
  speed: 1.4537440226532343e-06
  max_abs_torque: 145.04542876744526
  min_normal_force_mg: 1.0580914151945031
  max_friction_ratio: 0.4737459632741533
  swing_clearance_mid: 0.24752166566118186
  cost_of_transport: 1.4348408517488929
  torque_cost: 4464189918.9476347
  zero_dynamics_eigenvalue: 0.48607971258609817
  impact_friction_ratio: 0.5000014010096453
  liftoff_velocity: 0.068354613430813393
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18652.7
  max_constraint_violation: 0.0486314
  feasible: false
  evaluations: 989
  seconds: 0.170805
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -0.0486314
  constraint.eigenvalue: -0.41392
  constraint.phase_velocity: 0.000414921
  constraint.torque_q31: -0.105636
  constraint.torque_q32: -0.630231
  constraint.torque_q41: 0.0211219
  constraint.torque_q42: -0.963633
  constraint.normal_force: -0.765366
  constraint.friction+: -0.23303
  constraint.friction-: 0.0239254
  constraint.torso: 0.0129601
  constraint.clearance: 0.0118714
  constraint.corner_current_back: -3.98941
  constraint.corner_target_near: -3.35864
  constraint.clearance_mid: -3.95043
  constraint.swing_descent: -20.4976
  constraint.impact_friction+: 1.2531e-06
  constraint.impact_friction-: -0.894428
  constraint.liftoff: -0.1151
  constraint.speed_min: -0.0133726
