format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.082555302941820341
  theta_minus: 0.44486264983426804
bezier:
  degree: 5
  coefficients:
    q31: [0.26097203549114767, 0.49969738947528031, -0.15319629830423784, 0.74103178379939016, 0.49997432196548597, 0.2448626498342682]
    q32: [0.2448626498342682, 0.051117286948293011, 1.5, 0.18656640589839918, 0.05411757970469918, 0.26097203549114767]
    q41: [0.11294532313406401, -0.53482683340228099, 0.28230930734128024, 0.3960420388116408, 0.85778177260549482, 1.2]
    q42: [1.2, 1.3790528217349229, 1.1780573801135594, 1.7481955628798944, 0.82789279271656635, 0.11294532313406401]
properties:
  dtheta_plus: 0.46082942445232544
  step_length: 0.34999999999999992
  step_height: -0.20000000000000001
  step_duration: 1.16666294409086
  speed: 0.30000095723683312
  max_abs_torque: 150.79205408858735
  min_normal_force_mg: 1.0136881026272737
  max_friction_ratio: 0.28837736777301098
  swing_clearance_mid: 0.37369532698578001
  cost_of_transport: 1.4678878064999392
  torque_cost: 19963.605107758169
  zero_dynamics_eigenvalue: 0.43517669544556181
  impact_friction_ratio: 0.03396426040256479
  liftoff_velocity: 0.36078455287188094
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19963.6
  max_constraint_violation: 6.31909e-06
  feasible: true
  evaluations: 1939
  seconds: 0.359644
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: 6.82166e-07
  constraint.eigenvalue: -0.464823
  constraint.phase_velocity: -0.242821
  constraint.torque_q31: -4.60262e-06
  constraint.torque_q32: -0.611232
  constraint.torque_q41: -0.181051
  constraint.torque_q42: -0.95716
  constraint.normal_force: -0.822276
  constraint.friction+: -0.220215
  constraint.friction-: -0.289017
  constraint.torso: -0.147969
  constraint.contact_pull: 6.31909e-06
  constraint.reach: -0.4
  constraint.clearance: -2.91712e-08
  constraint.corner_previous_front: -2.52686
  constraint.corner_current_front: -0.4361
  constraint.clearance_mid: -6.47391
  constraint.swing_descent: -10.2233
  constraint.touchdown_forward: 6.28663e-08
  constraint.impact_friction+: -0.533657
  constraint.impact_friction-: -0.465767
  constraint.liftoff: -0.336259
  constraint.speed_min: -5.47572e-07
