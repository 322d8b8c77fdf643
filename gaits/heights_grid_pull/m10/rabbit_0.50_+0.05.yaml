format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36688268027907095
  theta_minus: 0.2843897451664199
bezier:
  degree: 5
  coefficients:
    q31: [-0.98978691729856116, -1.1637624908945772, -0.66077580643026268, 0.62701808955578819, -0.13360684475799295, -0.092239106981717001]
    q32: [-0.092239106981717001, -0.29676828071138667, -0.43497707762188076, -1.1802555510967967, -1.5, -0.98978691729856116]
    q41: [0.56274883118656061, 0.70396762727398066, 6.0463285116470176e-16, 8.1968389279923215e-17, 1.3464368328950503e-15, 0.070198061443854098]
    q42: [0.070198061443854098, 0.2436674318014577, 1.8, 1.7999999999999841, 1.3278706026631968, 0.56274883118656061]
properties:
  dtheta_plus: 0.77750375153065543
  step_length: 0.49999999999999994
  step_height: 0.050000000000000003
  step_duration: 1.2897489979071659
  speed: 0.38767233067157547
  max_abs_torque: 57.534848646663278
  min_normal_force_mg: 0.81642378975645791
  max_friction_ratio: 0.49999974786717044
  swing_clearance_mid: 0.18336626050774985
  cost_of_transport: 0.30891033552152758
  torque_cost: 2094.8415977558275
  zero_dynamics_eigenvalue: 0.51928318913097626
  impact_friction_ratio: 0.10256375529816203
  liftoff_velocity: 0.29598707837597299
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2094.84
  max_constraint_violation: 3.81422e-06
  feasible: true
  evaluations: 1193
  seconds: 0.283744
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -3.81422e-06
  constraint.eigenvalue: -0.380717
  constraint.phase_velocity: -1.46221
  constraint.torque_q31: -0.853874
  constraint.torque_q32: -0.947622
  constraint.torque_q41: -0.919178
  constraint.torque_q42: -0.99035
  constraint.normal_force: -0.616422
  constraint.friction+: 8.88982e-07
  constraint.friction-: -0.311885
  constraint.torso: -0.267617
  constraint.contact_pull: -0.067002
  constraint.reach: -0.4
  constraint.clearance: -1.82758e-07
  constraint.corner_current_back: -3.32667
  constraint.corner_target_near: -1.73042
  constraint.clearance_mid: -2.66733
  constraint.swing_descent: -11.2461
  constraint.touchdown_forward: 6.71031e-08
  constraint.impact_friction+: -0.599419
  constraint.impact_friction-: -0.395362
  constraint.liftoff: -0.246958
  constraint.speed_min: -0.292291
