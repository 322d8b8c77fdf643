format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3491316800568382
  theta_minus: 0.35324761449291681
bezier:
  degree: 5
  coefficients:
    q31: [-0.65757764229609772, -0.99222848262675323, -0.48762469464214869, 0.48373323941413016, 0.040409528399110432, 0.09384684540239413]
    q32: [0.09384684540239413, -0.11071513086005849, -0.13663780126210015, -0.66058223895007151, -0.66839216405415569, -0.65757764229609772]
    q41: [0.11050727771443693, 0.52261791764789856, 8.8091426514447235e-20, 0, 0, 0.012416891416963236]
    q42: [0.012416891416963236, 0.12512686226116432, 0.89220480432048721, 1.7233946026224871, 0.014800287510400951, 0.11050727771443693]
properties:
  dtheta_plus: 0.80834745688912057
  step_length: 0.54999999999999993
  step_duration: 1.2828187168573766
  speed: 0.4287433545929068
  max_abs_torque: 37.792296127527663
  min_normal_force_mg: 0.78746788635930443
  max_friction_ratio: 0.48301515804552553
  swing_clearance_mid: 0.078613648349888432
  cost_of_transport: 0.11869691138476365
  torque_cost: 817.68151695988854
  zero_dynamics_eigenvalue: 0.60414908249003663
  impact_friction_ratio: 0.2846048713751837
  liftoff_velocity: 0.36564549350476488
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 817.676
  max_constraint_violation: 7.09636e-06
  feasible: true
  evaluations: 2992
  seconds: 0.755529
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -3.37129e-06
  constraint.eigenvalue: -0.295851
  constraint.phase_velocity: -1.44163
  constraint.torque_q31: -0.937303
  constraint.torque_q32: -0.994162
  constraint.torque_q41: -0.991927
  constraint.torque_q42: -0.972668
  constraint.normal_force: -0.587467
  constraint.friction+: -0.0133742
  constraint.friction-: -0.257432
  constraint.torso: -0.389738
  constraint.contact_pull: 7.09636e-06
  constraint.reach: -0.4
  constraint.clearance: -5.3401e-07
  constraint.clearance_mid: -0.572273
  constraint.swing_descent: -4.34162
  constraint.touchdown_forward: -5.61338e-07
  constraint.impact_friction+: -0.754637
  constraint.impact_friction-: -0.207168
  constraint.liftoff: -0.285187
  constraint.speed_min: -0.429211
