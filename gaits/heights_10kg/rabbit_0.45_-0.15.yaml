format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12292303656303513
  theta_minus: 0.50141303801419868
bezier:
  degree: 5
  coefficients:
    q31: [-0.085674787341997974, 0.13306253439593885, -0.0068702199339008754, 0.27137850983636891, 0.18694531515120266, 0.18847347126815611]
    q32: [0.18847347126815611, 0.082870873177259635, -0.65730350938663784, -0.53825663745469632, -0.37077347134025762, -0.085674787341997974]
    q41: [0.12685074408917257, -0.092572923883986441, 4.6800754092617234e-18, 0.12839998476546871, 0.55036707025296561, 0.82722637602333216]
    q42: [0.82722637602333216, 1.1898271427530145, 1.8, 1.8, 1.054056079166356, 0.12685074408917257]
properties:
  dtheta_plus: 0.89098116372680614
  step_length: 0.44999999999999984
  step_height: -0.14999999999999999
  step_duration: 0.62710521707233635
  speed: 0.71758293145900032
  max_abs_torque: 23.133251318691393
  min_normal_force_mg: 0.19585282035071547
  max_friction_ratio: 0.28172460644022701
  swing_clearance_mid: 0.2295149183504773
  cost_of_transport: 0.23414950357971676
  torque_cost: 165.87607801532116
  zero_dynamics_eigenvalue: 0.29124683931906237
  impact_friction_ratio: 0.20187098780443352
  liftoff_velocity: 0.72135832064872107
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 165.875
  max_constraint_violation: 8.2876e-06
  feasible: true
  evaluations: 664
  seconds: 0.133319
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -8.2876e-06
  constraint.eigenvalue: -0.608753
  constraint.phase_velocity: -9.56638
  constraint.torque_q31: -0.997185
  constraint.torque_q32: -0.989015
  constraint.torque_q41: -0.983161
  constraint.torque_q42: -0.976216
  constraint.normal_force: 4.21545e-06
  constraint.friction+: -0.0745532
  constraint.friction-: -0.119328
  constraint.torso: -0.832211
  constraint.clearance: -1.30184e-07
  constraint.corner_previous_front: -0.0881551
  constraint.corner_current_front: -3.57171
  constraint.clearance_mid: -3.5903
  constraint.swing_descent: -5.99753
  constraint.impact_friction+: -0.687992
  constraint.impact_friction-: -0.292234
  constraint.liftoff: -0.322484
