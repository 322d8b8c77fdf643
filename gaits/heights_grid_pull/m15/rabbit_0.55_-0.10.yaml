format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26466452602226481
  theta_minus: 0.46918164670099799
bezier:
  degree: 5
  coefficients:
    q31: [-0.15473491875871609, -0.08919484064899845, -0.20808285786000835, 0.4939237705291995, 0.13843679089232547, 0.23994177703153147]
    q32: [0.23994177703153147, 0.22924508643572655, -0.56260181725250369, -0.74312713784607121, -0.27925136657962024, -0.15473491875871609]
    q41: [0.0063781146483983088, -0.015015170103166883, 0, 0.043747642240240178, 0.58269167277289258, 0.68471706851442893]
    q42: [0.68471706851442893, 0.7402471261159399, 1.3329982602202797, 1.761656248466426, 0, 0.0063781146483983088]
properties:
  dtheta_plus: 0.89237080334728081
  step_length: 0.55000000000000027
  step_height: -0.10000000000000001
  step_duration: 1.4604866906252798
  speed: 0.37658679365611208
  max_abs_torque: 62.284131156754526
  min_normal_force_mg: 1.086976562915934
  max_friction_ratio: 0.50000470069510483
  swing_clearance_mid: 0.11533713417034586
  cost_of_transport: 0.23019973660172557
  torque_cost: 1861.9711975911641
  zero_dynamics_eigenvalue: 0.48419719048105553
  impact_friction_ratio: 0.25148306076143728
  liftoff_velocity: 0.4531446246858819
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1861.97
  max_constraint_violation: 5.77512e-06
  feasible: true
  evaluations: 2040
  seconds: 0.496373
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 2.78361e-07
  constraint.eigenvalue: -0.415803
  constraint.phase_velocity: -2.13673e-05
  constraint.torque_q31: -0.91431
  constraint.torque_q32: -0.987802
  constraint.torque_q41: -0.828396
  constraint.torque_q42: -0.962954
  constraint.normal_force: -0.888518
  constraint.friction+: 5.77512e-06
  constraint.friction-: -0.405219
  constraint.torso: -0.768147
  constraint.contact_pull: 2.66092e-07
  constraint.reach: -0.4
  constraint.clearance: 1.52385e-06
  constraint.corner_previous_front: -4.72412e-08
  constraint.corner_current_front: -1.90926
  constraint.clearance_mid: -1.30674
  constraint.swing_descent: -4.97828
  constraint.touchdown_forward: -0.116869
  constraint.impact_friction+: -0.728791
  constraint.impact_friction-: -0.241013
  constraint.liftoff: -0.266135
  constraint.speed_min: -0.255285
