format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30265275355904192
  theta_minus: 0.46900872911634495
bezier:
  degree: 5
  coefficients:
    q31: [-0.24579102872328368, -0.31274674812927095, 0.073215336162749889, 0.12454022445566236, 0.41384225841706884, 0.52828249983336817]
    q32: [0.52828249983336817, 0.40136611460330474, 0.023857625140661382, -1.3847303757727241, -0.3475965001644048, -0.24579102872328368]
    q41: [0.027169596420547566, 0.13826409083474059, 0, 0, 1.4583545823862107e-14, 0.022345504658017663]
    q42: [0.022345504658017663, 0.18408988327623266, 0.84718109424789068, 1.799999999999186, 7.9257311214135087e-14, 0.027169596420547566]
properties:
  dtheta_plus: 0.92299765502983844
  step_length: 0.59999999999999987
  step_height: -0.050000000000000003
  step_duration: 1.324375641931641
  speed: 0.45304366903402282
  max_abs_torque: 42.53243512436439
  min_normal_force_mg: 1.003132250810822
  max_friction_ratio: 0.4188443049009235
  swing_clearance_mid: 0.069613801401542386
  cost_of_transport: 0.17456084330483168
  torque_cost: 894.11180122386236
  zero_dynamics_eigenvalue: 0.53741644609521255
  impact_friction_ratio: 0.27928778940637056
  liftoff_velocity: 0.47931039036922496
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 894.11
  max_constraint_violation: 2.74951e-06
  feasible: true
  evaluations: 837
  seconds: 0.200721
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.08506e-06
  constraint.eigenvalue: -0.362584
  constraint.phase_velocity: -0.614245
  constraint.torque_q31: -0.919599
  constraint.torque_q32: -0.95853
  constraint.torque_q41: -0.975919
  constraint.torque_q42: -0.991385
  constraint.normal_force: -0.804867
  constraint.friction+: -0.0892859
  constraint.friction-: -0.399154
  constraint.torso: -0.876972
  constraint.contact_pull: 2.74951e-06
  constraint.reach: -0.4
  constraint.clearance: -4.5407e-09
  constraint.corner_previous_front: -0.0236356
  constraint.corner_current_front: -0.986208
  constraint.clearance_mid: -0.392276
  constraint.swing_descent: -4.83871
  constraint.touchdown_forward: -7.84307e-08
  constraint.impact_friction+: -0.750565
  constraint.impact_friction-: -0.212577
  constraint.liftoff: -0.308792
  constraint.speed_min: -0.510177
