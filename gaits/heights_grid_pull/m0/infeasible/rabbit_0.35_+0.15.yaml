format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39046476713343725
  theta_minus: 0.12903657497587218
bezier:
  degree: 5
  coefficients:
    q31: [-1.2463608913108115, -2.3504300317272779, -0.25555283351067715, -1.1673603875678029, 0.26375805622804099, -0.41531459298556667]
    q32: [-0.41531459298556667, -1.6973422837527212, 1.5, -1.4999999999975711, -1.499999999997258, -1.2463608913108115]
    q41: [1.2000012, 1.7266034684526157, 0, 1.8, 0, 0.57691128756812871]
    q42: [0.57691128756812871, 1.5498921882703063, 1.8, 1.8, 1.7999999999874039, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.35000000000000003
  step_height: 0.14999999999999999
  step_duration: 519501.34210931079
  speed: 6.7372299478363008e-07
  max_abs_torque: 65.167183047989084
  min_normal_force_mg: 0.66150919622587934
  max_friction_ratio: 0.40030638874881835
  swing_clearance_mid: 0.26677320054940429
  cost_of_transport: 0.94583627014985561
  torque_cost: 4043607677.7724018
  zero_dynamics_eigenvalue: 0.37109204100549459
  impact_friction_ratio: 0.27804006772828677
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18312
  max_constraint_violation: 0.657073
  feasible: false
  evaluations: 914
  seconds: 0.247468
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -0.657073
  constraint.eigenvalue: -0.528908
  constraint.phase_velocity: -0.389587
  constraint.torque_q31: -0.00738089
  constraint.torque_q32: -0.45766
  constraint.torque_q41: -0.591166
  constraint.torque_q42: -0.961131
  constraint.normal_force: -0.173492
  constraint.friction+: 0.337794
  constraint.friction-: -0.0963149
  constraint.torso: 0.00179983
  constraint.contact_pull: 0.298743
  constraint.reach: 6.82354e-07
  constraint.clearance: 0.0241278
  constraint.corner_current_back: -3.97939
  constraint.corner_target_near: -1.88006
  constraint.clearance_mid: -4.33546
  constraint.swing_descent: -29.1534
  constraint.touchdown_forward: -14.579
  constraint.impact_friction+: -0.213848
  constraint.impact_friction-: -0.749605
  constraint.liftoff: -0.215244
  constraint.speed_min: 0.0123033
