format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23193857415217145
  theta_minus: 0.35020853937011637
bezier:
  degree: 5
  coefficients:
    q31: [-0.16712387633591591, -0.022746245980848928, -0.075022645768558924, 0.13579515480926199, 0.06198346853449737, 0.17574939250191113]
    q32: [0.17574939250191113, 0.23859534629976817, -0.69707503391836367, -0.77065091062953472, -0.34165063160968562, -0.16712387633591591]
    q41: [0.016353459457363575, 0.020450041763926834, 1.0621160381943935e-15, 3.732074051853928e-15, 0.37099128805685178, 0.49490114882628505]
    q42: [0.49490114882628505, 0.61985678288844048, 1.7999999999988439, 0.64449981506011622, 1.2052951363359793e-13, 0.016353459457363575]
properties:
  dtheta_plus: 0.93717041107906607
  step_length: 0.44999999999999996
  step_height: -0.050000000000000003
  step_duration: 1.2901467234211841
  speed: 0.34879753738915786
  max_abs_torque: 38.248924952554482
  min_normal_force_mg: 1.0562793642124522
  max_friction_ratio: 0.40403072485875596
  swing_clearance_mid: 0.074258568427218286
  cost_of_transport: 0.184659040260164
  torque_cost: 935.81011674547995
  zero_dynamics_eigenvalue: 0.55089842730697303
  impact_friction_ratio: 0.20160047184543758
  liftoff_velocity: 0.46898051506299271
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 935.81
  max_constraint_violation: 2.72225e-06
  feasible: true
  evaluations: 716
  seconds: 0.116633
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 2.27131e-07
  constraint.eigenvalue: -0.349102
  constraint.phase_velocity: -1.28433e-05
  constraint.torque_q31: -0.966032
  constraint.torque_q32: -0.942388
  constraint.torque_q41: -0.935102
  constraint.torque_q42: -0.994074
  constraint.normal_force: -0.857597
  constraint.friction+: -0.11862
  constraint.friction-: -0.451669
  constraint.torso: -0.873424
  constraint.contact_pull: 1.94847e-07
  constraint.reach: -0.34939
  constraint.clearance: 2.72225e-06
  constraint.corner_previous_front: -0.0566357
  constraint.corner_current_front: -1.24696
  constraint.clearance_mid: -0.485171
  constraint.swing_descent: -4.5852
  constraint.touchdown_forward: -1.32571
  constraint.impact_friction+: -0.687763
  constraint.impact_friction-: -0.292514
  constraint.liftoff: -0.32436
  constraint.speed_min: -0.162656
