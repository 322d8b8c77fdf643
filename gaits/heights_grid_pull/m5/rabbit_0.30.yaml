format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19187072570725835
  theta_minus: 0.18755205175673531
bezier:
  degree: 5
  coefficients:
    q31: [-0.3223911206840418, -0.2354740996555012, -0.0763145655855057, 0.19303691529250019, 0.10425851691974296, 0.049296697973525108]
    q32: [0.049296697973525108, -0.080020760158680412, -0.38424187511099778, -0.97010795382897919, -0.54111337394561221, -0.3223911206840418]
    q41: [0.20587079495288343, 0.060687253986075357, 2.4934085103507753e-16, 0, 0.0070728626697485458, 0.22134071256573698]
    q42: [0.22134071256573698, 0.4903096131113085, 1.8, 1.8, 0.53684814173266049, 0.20587079495288343]
properties:
  dtheta_plus: 0.58504020685505997
  step_length: 0.30000000000000004
  step_duration: 0.99996447379779319
  speed: 0.30001065823930884
  max_abs_torque: 19.725866115557483
  min_normal_force_mg: 0.83649647622637824
  max_friction_ratio: 0.27609733236037481
  swing_clearance_mid: 0.16591592051203313
  cost_of_transport: 0.18344630865344805
  torque_cost: 522.57646942400072
  zero_dynamics_eigenvalue: 0.73717852554493002
  impact_friction_ratio: 0.096649712209664881
  liftoff_velocity: 0.30020820752463939
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 522.567
  max_constraint_violation: 5.97885e-06
  feasible: true
  evaluations: 680
  seconds: 0.162428
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 4.66405e-06
  constraint.eigenvalue: -0.162821
  constraint.phase_velocity: -0.614881
  constraint.torque_q31: -0.983164
  constraint.torque_q32: -0.994494
  constraint.torque_q41: -0.990015
  constraint.torque_q42: -0.994358
  constraint.normal_force: -0.6365
  constraint.friction+: -0.187296
  constraint.friction-: -0.400902
  constraint.torso: -0.919856
  constraint.contact_pull: 2.28291e-06
  constraint.reach: -0.4
  constraint.clearance: 3.4627e-07
  constraint.clearance_mid: -2.31832
  constraint.swing_descent: -5.00654
  constraint.touchdown_forward: 2.36367e-06
  constraint.impact_friction+: -0.593882
  constraint.impact_friction-: -0.40148
  constraint.liftoff: -0.396612
  constraint.speed_min: 5.97885e-06
