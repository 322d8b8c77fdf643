format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58221205282797484
  theta_minus: 0.0739127923320268
bezier:
  degree: 5
  coefficients:
    q31: [-1.3916589502996919, -2.2906765646613274, -0.64154176603013857, 0.30512596238172601, 0.2071070064149575, -0.35557599827947894]
    q32: [-0.35557599827947894, -1.2800875940839167, 1.1047573809517064, -1.4999895480526879, -1.4999999970855455, -1.3916589502996919]
    q41: [0.9500789450856737, 1.186379577819467, 0, 0, 0, 0.19016273136525086]
    q42: [0.19016273136525086, 0.46932200904486204, 1.8, 1.8, 1.7999996454505898, 0.9500789450856737]
properties:
  dtheta_plus: 0
  step_length: 0.4499999999999999
  step_height: 0.20000000000000001
  step_duration: 656124.84516000131
  speed: 6.8584508469613553e-07
  max_abs_torque: 150.6522478283477
  min_normal_force_mg: 0.32930299504726346
  max_friction_ratio: 1.751584378001336
  swing_clearance_mid: 0.20879454841822864
  cost_of_transport: 1.584493072497597
  torque_cost: 10388665005.095675
  zero_dynamics_eigenvalue: 0.45610498087661772
  impact_friction_ratio: 0.13142387761073887
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9.2338e+09
  max_constraint_violation: 217.435
  feasible: false
  evaluations: 1152
  seconds: 0.360458
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.15181
  constraint.eigenvalue: -0.443895
  constraint.phase_velocity: 217.435
  constraint.torque_q31: -0.0103026
  constraint.torque_q32: -0.583146
  constraint.torque_q41: -0.71453
  constraint.torque_q42: -0.982337
  constraint.normal_force: -0.132073
  constraint.friction+: -0.471018
  constraint.friction-: 0.478053
  constraint.torso: 0.116991
  constraint.contact_pull: -0.332073
  constraint.reach: -0.4
  constraint.clearance: 0.237497
  constraint.corner_current_back: -4.58746
  constraint.corner_target_near: -1.37784
  constraint.clearance_mid: -3.17589
  constraint.swing_descent: -18.4468
  constraint.touchdown_forward: 1.6382
  constraint.impact_friction+: -0.62604
  constraint.impact_friction-: -0.365434
  constraint.liftoff: -0.186695
  constraint.speed_min: 0.999997
