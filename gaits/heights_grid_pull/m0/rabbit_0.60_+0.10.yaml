format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42108163958403588
  theta_minus: 0.40831661929253354
bezier:
  degree: 5
  coefficients:
    q31: [-1.1929705687035645, -2.0222135772600471, -0.89114330292204325, 1.2771207234765556, 0.49056164948233733, 0.087379685062291712]
    q32: [0.087379685062291712, -0.63181946742096096, 0.26118535995495612, -1.4350353387821317, -1.3944791471686524, -1.1929705687035645]
    q41: [1.0472285541120454, 1.4834551922092376, 0, 0.099472622182512821, 0, 0.14532456433347188]
    q42: [0.14532456433347188, 0.38997488574646599, 1.8, 1.8, 1.8, 1.0472285541120454]
properties:
  dtheta_plus: 0.71746714455238403
  step_length: 0.60000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.3150482605992975
  speed: 0.45625701959148357
  max_abs_torque: 88.751684938299974
  min_normal_force_mg: 0.61165306815766973
  max_friction_ratio: 0.45108359648057833
  swing_clearance_mid: 0.20713747255607184
  cost_of_transport: 0.53277910416810803
  torque_cost: 4012.3997293864168
  zero_dynamics_eigenvalue: 0.37694398901162507
  impact_friction_ratio: 0.068743497589381225
  liftoff_velocity: 0.13381501848931193
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4012.39
  max_constraint_violation: 3.45418e-06
  feasible: true
  evaluations: 3683
  seconds: 0.878021
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: -3.45418e-06
  constraint.eigenvalue: -0.523056
  constraint.phase_velocity: -3.98938
  constraint.torque_q31: -0.863293
  constraint.torque_q32: -0.881885
  constraint.torque_q41: -0.649916
  constraint.torque_q42: -0.982953
  constraint.normal_force: -0.411653
  constraint.friction+: -0.0299196
  constraint.friction-: -0.102411
  constraint.torso: 3.28404e-12
  constraint.contact_pull: -0.0306183
  constraint.reach: -1.2701e-12
  constraint.clearance: -4.54914e-13
  constraint.corner_current_back: -3.75849
  constraint.corner_target_near: -4.13894
  constraint.clearance_mid: -3.14275
  constraint.swing_descent: -16.1741
  constraint.touchdown_forward: -1.32381
  constraint.impact_friction+: -0.430241
  constraint.impact_friction-: -0.567404
  constraint.liftoff: -0.129385
  constraint.speed_min: -0.520951
