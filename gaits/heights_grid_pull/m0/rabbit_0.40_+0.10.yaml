format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31350599957007785
  theta_minus: 0.23636373954871034
bezier:
  degree: 5
  coefficients:
    q31: [-1.1156879976132619, -1.7819038493830421, -0.75099079850986794, 0.47500843136389409, 0.26620747229956537, -0.23828664427967047]
    q32: [-0.23828664427967047, -1.0357054002419936, 0.50917739260426886, -1.5, -1.3500422534284122, -1.1156879976132619]
    q41: [1.0140941052431895, 1.2381484010382664, 1.2334338267961962e-19, 1.229379698808788e-16, 0, 0.35903087681358303]
    q42: [0.35903087681358303, 0.84642409162887677, 1.8, 1.6851551165908973, 1.8, 1.0140941052431895]
properties:
  dtheta_plus: 0.4393256704687834
  step_length: 0.40000000000000008
  step_height: 0.10000000000000001
  step_duration: 1.3043481201992662
  speed: 0.30666659751761038
  max_abs_torque: 81.978419501517521
  min_normal_force_mg: 0.65820481025496291
  max_friction_ratio: 0.32898104912927212
  swing_clearance_mid: 0.23980513891198396
  cost_of_transport: 0.63484902162851808
  torque_cost: 4686.7885915375427
  zero_dynamics_eigenvalue: 0.46234794996019335
  impact_friction_ratio: 0.17860239517485291
  liftoff_velocity: 0.14588672513036791
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4686.78
  max_constraint_violation: 4.84174e-06
  feasible: true
  evaluations: 3808
  seconds: 0.923345
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -4.84174e-06
  constraint.eigenvalue: -0.437652
  constraint.phase_velocity: -1.06713
  constraint.torque_q31: -0.904509
  constraint.torque_q32: -0.897666
  constraint.torque_q41: -0.70131
  constraint.torque_q42: -0.983972
  constraint.normal_force: -0.458204
  constraint.friction+: -0.247849
  constraint.friction-: -0.218681
  constraint.torso: 1.58931e-10
  constraint.contact_pull: 3.61338e-06
  constraint.reach: 3.22586e-11
  constraint.clearance: -2.99691e-11
  constraint.corner_current_back: -4.40961
  constraint.corner_target_near: -2.8988
  constraint.clearance_mid: -3.7961
  constraint.swing_descent: -21.7341
  constraint.touchdown_forward: -5.32992
  constraint.impact_friction+: -0.316391
  constraint.impact_friction-: -0.668031
  constraint.liftoff: -0.23563
  constraint.speed_min: -0.0223249
