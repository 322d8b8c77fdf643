format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28111596417725626
  theta_minus: 0.28983148505027473
bezier:
  degree: 5
  coefficients:
    q31: [-0.48358708627335056, -0.48997340478545132, -0.35530427101712853, 0.33466326259964185, 0.027086549808154569, 0.1531440148225752]
    q32: [0.1531440148225752, 0.18177558402707139, -0.54877674550082323, -0.63364437282216424, -0.64425875269599009, -0.48358708627335056]
    q41: [0.14348459244113163, 0.3015053888904784, 0, 0, 1.1645114837970528e-17, 0.011917288704342183]
    q42: [0.011917288704342183, 0.07592256686322163, 1.772456303539681, 1.4647315326954256, 0.19965130517394203, 0.14348459244113163]
properties:
  dtheta_plus: 0.9081719609486556
  step_length: 0.44999999999999996
  step_duration: 1.1267083531286406
  speed: 0.39939350653648853
  max_abs_torque: 35.795174311647884
  min_normal_force_mg: 0.74557251087688059
  max_friction_ratio: 0.47269390895715596
  swing_clearance_mid: 0.11664227257499038
  cost_of_transport: 0.10738383231588949
  torque_cost: 461.95677901590182
  zero_dynamics_eigenvalue: 0.67891680384027642
  impact_friction_ratio: 0.2055618529316115
  liftoff_velocity: 0.35341849041867324
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 461.956
  max_constraint_violation: 3.09074e-06
  feasible: true
  evaluations: 4418
  seconds: 1.09785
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
  constraint.periodicity: -1.44981e-06
  constraint.eigenvalue: -0.221083
  constraint.phase_velocity: -1.41645
  constraint.torque_q31: -0.943053
  constraint.torque_q32: -0.971628
  constraint.torque_q41: -0.984938
  constraint.torque_q42: -0.967638
  constraint.normal_force: -0.545572
  constraint.friction+: -0.020358
  constraint.friction-: -0.261015
  constraint.torso: -0.729368
  constraint.contact_pull: 3.09074e-06
  constraint.reach: -0.4
  constraint.clearance: 3.38804e-10
  constraint.clearance_mid: -1.33285
  constraint.swing_descent: -3.64897
  constraint.touchdown_forward: -1.90411e-09
  constraint.impact_friction+: -0.691111
  constraint.impact_friction-: -0.288408
  constraint.liftoff: -0.286411
  constraint.speed_min: -0.331331
