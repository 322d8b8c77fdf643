format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26620572669046971
  theta_minus: 0.18869866112662223
bezier:
  degree: 5
  coefficients:
    q31: [-0.76423177311789448, -0.69362373913591702, -0.5112911470070497, 0.53607005635657856, -0.058997962376479959, -0.058213566249686488]
    q32: [-0.058213566249686488, -0.23019181025825824, -0.75975550192066665, -1.4584000652998415, -1.4711261984512074, -0.76423177311789448]
    q41: [0.6262766799467403, 0.40008343475618569, 7.577542981851578e-16, 0, 0, 0.12404904184450824]
    q42: [0.12404904184450824, 0.32944623161450004, 1.8, 1.8, 1.7999999999999987, 0.6262766799467403]
properties:
  dtheta_plus: 0.63462557650252416
  step_length: 0.35000000000000009
  step_height: 0.050000000000000003
  step_duration: 1.1666632175948486
  speed: 0.30000088690680388
  max_abs_torque: 41.554147948622372
  min_normal_force_mg: 0.65397618850929118
  max_friction_ratio: 0.38187769293843332
  swing_clearance_mid: 0.21886188207086577
  cost_of_transport: 0.41771750967010268
  torque_cost: 1545.4422696614145
  zero_dynamics_eigenvalue: 0.56368927734400132
  impact_friction_ratio: 0.0058415850385844957
  liftoff_velocity: 0.41658513824292515
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1545.44
  max_constraint_violation: 2.43788e-06
  feasible: true
  evaluations: 1105
  seconds: 0.275465
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -2.43788e-06
  constraint.eigenvalue: -0.336311
  constraint.phase_velocity: -1.18329
  constraint.torque_q31: -0.936391
  constraint.torque_q32: -0.923255
  constraint.torque_q41: -0.960836
  constraint.torque_q42: -0.961768
  constraint.normal_force: -0.453975
  constraint.friction+: -0.0772483
  constraint.friction-: -0.340969
  constraint.torso: -0.576547
  constraint.contact_pull: -0.0668117
  constraint.reach: -3.83928e-10
  constraint.clearance: -5.299e-10
  constraint.corner_current_back: -2.98168
  constraint.corner_target_near: -3.9752
  constraint.clearance_mid: -3.37724
  constraint.swing_descent: -19.4276
  constraint.touchdown_forward: 2.78313e-09
  constraint.impact_friction+: -0.49415
  constraint.impact_friction-: -0.505833
  constraint.liftoff: -0.462531
  constraint.speed_min: -2.51401e-05
