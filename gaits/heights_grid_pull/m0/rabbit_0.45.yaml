format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27961074321629986
  theta_minus: 0.29173598581436322
bezier:
  degree: 5
  coefficients:
    q31: [-0.49250836827323707, -0.53346779652711218, -0.267984707109505, 0.29600516919133113, 0.064655264868396886, 0.14530075153830141]
    q32: [0.14530075153830141, 0.1356238852373457, -0.25622755296247723, -0.67301436745054988, -0.61445579709431641, -0.49250836827323707]
    q41: [0.17348837225566247, 0.35241706714455867, 1.5072951296390275e-18, 1.0566736016997397e-19, 0, 0.040563590693911675]
    q42: [0.040563590693911675, 0.13356046575677416, 1.2345972685293434, 1.2637554658505068, 0.21474557777340683, 0.17348837225566247]
properties:
  dtheta_plus: 0.8968448403598801
  step_length: 0.45000000000000001
  step_duration: 1.0847775435452571
  speed: 0.41483159628223437
  max_abs_torque: 28.185891430002094
  min_normal_force_mg: 0.71477810894397642
  max_friction_ratio: 0.44377297603795735
  swing_clearance_mid: 0.072754525727911024
  cost_of_transport: 0.092052073365978163
  torque_cost: 434.68271592429414
  zero_dynamics_eigenvalue: 0.67111772965837579
  impact_friction_ratio: 0.18908908266101684
  liftoff_velocity: 0.34138085668528839
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 434.682
  max_constraint_violation: 2.68291e-06
  feasible: true
  evaluations: 3927
  seconds: 0.951862
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.4901e-06
  constraint.eigenvalue: -0.228882
  constraint.phase_velocity: -1.43452
  constraint.torque_q31: -0.964691
  constraint.torque_q32: -0.99181
  constraint.torque_q41: -0.991636
  constraint.torque_q42: -0.985459
  constraint.normal_force: -0.514778
  constraint.friction+: -0.0401893
  constraint.friction-: -0.253323
  constraint.torso: -0.740488
  constraint.contact_pull: 2.68291e-06
  constraint.reach: -0.4
  constraint.clearance: 7.7693e-10
  constraint.clearance_mid: -0.455091
  constraint.swing_descent: -3.65538
  constraint.touchdown_forward: -1.82191e-09
  constraint.impact_friction+: -0.677091
  constraint.impact_friction-: -0.305497
  constraint.liftoff: -0.286196
  constraint.speed_min: -0.382792
