format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.7275508139775847
  theta_minus: 0.085999055065913071
bezier:
  degree: 5
  coefficients:
    q31: [-1.0516149935798134, -2.2227327243506161, -0.24571290763866316, 0.38990278811296769, 0.061826312161589722, -0.21796992505534929]
    q32: [-0.21796992505534929, -1.3263168914315862, -0.50011739602047811, -0.58774667821995763, -0.77548374279898902, -1.0516149935798134]
    q41: [0.10362440607389622, 0.5574072669900354, 0, 0, 7.3771326925492648e-12, 0.063434007111963731]
    q42: [0.063434007111963731, 0.3259904649879658, 1.8, 1.8, 0.031874119553761335, 0.10362440607389622]
properties:
  dtheta_plus: 0
  step_length: 0.60000000000000009
  step_height: 0.20000000000000001
  step_duration: 813549.86904349655
  speed: 7.3750856933383759e-07
  max_abs_torque: 92.35138060335052
  min_normal_force_mg: 0.54462799036448939
  max_friction_ratio: 1.0886930370736838
  swing_clearance_mid: 0.10241467723747133
  cost_of_transport: 0.69740909381788907
  torque_cost: 4434367525.1079426
  zero_dynamics_eigenvalue: 0.49367003168886603
  impact_friction_ratio: 0.754961319210806
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.46441e+09
  max_constraint_violation: 84.3501
  feasible: false
  evaluations: 920
  seconds: 0.283857
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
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
  constraint.periodicity: -1.15904
  constraint.eigenvalue: -0.40633
  constraint.phase_velocity: 84.3501
  constraint.torque_q31: -0.0801019
  constraint.torque_q32: -0.874625
  constraint.torque_q41: -0.883082
  constraint.torque_q42: -0.990184
  constraint.normal_force: -0.347621
  constraint.friction+: -0.463685
  constraint.friction-: 0.324817
  constraint.torso: 0.0348516
  constraint.contact_pull: -0.403904
  constraint.reach: -0.4
  constraint.clearance: 0.23811
  constraint.corner_current_back: -2.0118
  constraint.corner_target_near: 0.0853679
  constraint.clearance_mid: -1.04829
  constraint.swing_descent: -5.23651
  constraint.touchdown_forward: 1.64813
  constraint.impact_friction+: -1.00158
  constraint.impact_friction-: 0.203483
  constraint.liftoff: -0.298644
  constraint.speed_min: 0.999997
