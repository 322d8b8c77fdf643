format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13621256314916624
  theta_minus: 0.54839786617734176
bezier:
  degree: 5
  coefficients:
    q31: [-0.098481009034109057, 0.11713436065095625, 0.044848599451891916, 0.33683016008231897, 0.26794027535752402, 0.29829461087950015]
    q32: [0.29829461087950015, 0.19502940196022067, -0.48856059493259246, -0.53466825714742694, -0.39899630735570402, -0.098481009034109057]
    q41: [0.12693038189134956, -0.063482041144333895, 1.2661872012030909e-17, 0.027876778271677397, 0.44679609789965552, 0.70260000071714712]
    q42: [0.70260000071714712, 1.0696192145030337, 1.8, 1.8, 1.109565877211238, 0.12693038189134956]
properties:
  dtheta_plus: 1.0196987857556601
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.60946222172314346
  speed: 0.82039539478975587
  max_abs_torque: 26.941500283543682
  min_normal_force_mg: 0.19387849144747515
  max_friction_ratio: 0.38204712696765858
  swing_clearance_mid: 0.2350214509836257
  cost_of_transport: 0.2061570425569644
  torque_cost: 141.77607485103289
  zero_dynamics_eigenvalue: 0.30802658314975345
  impact_friction_ratio: 0.22765805979718057
  liftoff_velocity: 0.74942188131896481
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 141.776
  max_constraint_violation: 6.26999e-06
  feasible: true
  evaluations: 749
  seconds: 0.187399
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -6.26999e-06
  constraint.eigenvalue: -0.591973
  constraint.phase_velocity: -13.8907
  constraint.torque_q31: -0.997416
  constraint.torque_q32: -0.991891
  constraint.torque_q41: -0.978755
  constraint.torque_q42: -0.96774
  constraint.normal_force: 3.91393e-06
  constraint.friction+: -0.0493317
  constraint.friction-: -0.129162
  constraint.clearance: -4.64712e-08
  constraint.corner_previous_front: -0.0922049
  constraint.corner_current_front: -3.57857
  constraint.clearance_mid: -3.70043
  constraint.swing_descent: -5.23443
  constraint.impact_friction+: -0.709504
  constraint.impact_friction-: -0.265547
  constraint.liftoff: -0.314215
