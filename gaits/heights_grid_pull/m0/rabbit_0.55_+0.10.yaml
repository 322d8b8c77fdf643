format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39674473013502942
  theta_minus: 0.35743753139483136
bezier:
  degree: 5
  coefficients:
    q31: [-1.2154149896391502, -1.8920640947347982, -0.75701478000005262, 0.92717594769170553, 0.32450053151397174, -0.041389910582336986]
    q32: [-0.041389910582336986, -0.68689671441710776, 0.40801482281939566, -1.5, -1.5, -1.2154149896391502]
    q41: [1.0034148776904395, 1.3215186342329723, 5.5090228796031643e-22, 3.1763735522036263e-22, 0, 0.16372924263653477]
    q42: [0.16372924263653477, 0.41990203159478851, 1.8, 1.7948428118456772, 1.8, 1.0034148776904395]
properties:
  dtheta_plus: 0.69090526403980601
  step_length: 0.55000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.3089528111046904
  speed: 0.42018321465372588
  max_abs_torque: 88.073365901680006
  min_normal_force_mg: 0.64633265010675567
  max_friction_ratio: 0.40688098173697584
  swing_clearance_mid: 0.2147046218328692
  cost_of_transport: 0.51973102894044865
  torque_cost: 3808.9068820070934
  zero_dynamics_eigenvalue: 0.39725633171465302
  impact_friction_ratio: 0.086818890697198489
  liftoff_velocity: 0.15765542810673341
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3808.9
  max_constraint_violation: 1.71185e-06
  feasible: true
  evaluations: 3933
  seconds: 1.00329
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.71185e-06
  constraint.eigenvalue: -0.502744
  constraint.phase_velocity: -2.11923
  constraint.torque_q31: -0.852881
  constraint.torque_q32: -0.857842
  constraint.torque_q41: -0.655247
  constraint.torque_q42: -0.97868
  constraint.normal_force: -0.446332
  constraint.friction+: -0.136233
  constraint.friction-: -0.127813
  constraint.torso: -2.42728e-12
  constraint.contact_pull: -0.0961174
  constraint.reach: -0.0859413
  constraint.clearance: 9.78384e-13
  constraint.corner_current_back: -4.03579
  constraint.corner_target_near: -3.52728
  constraint.clearance_mid: -3.29409
  constraint.swing_descent: -17.2632
  constraint.touchdown_forward: -2.50334
  constraint.impact_friction+: -0.411633
  constraint.impact_friction-: -0.58462
  constraint.liftoff: -0.164663
  constraint.speed_min: -0.400646
