format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42635797253655799
  theta_minus: 0.36148540607997837
bezier:
  degree: 5
  coefficients:
    q31: [-1.1915779808858658, -1.6536752269470385, -0.63285761180809574, 0.56806891572881557, -0.16282925098821346, -0.13366716031288084]
    q32: [-0.13366716031288084, -0.41257937451436028, -0.23245108273893944, -0.41508467567403118, -1.5, -1.1915779808858658]
    q41: [0.57812383924397548, 1.0839201544289465, 5.7439421735682242e-21, 5.3601303693436193e-21, 0, 0.037988955331078496]
    q42: [0.037988955331078496, 0.18967854219775154, 1.8, 1.297390999714598, 1.3885502785560169, 0.57812383924397548]
properties:
  dtheta_plus: 0.81420397946750012
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.3541906857334873
  speed: 0.44306906429135151
  max_abs_torque: 68.63036466366475
  min_normal_force_mg: 0.71606784207956298
  max_friction_ratio: 0.49999996145975817
  swing_clearance_mid: 0.17129808394924656
  cost_of_transport: 0.32818773094724885
  torque_cost: 2539.5745235581521
  zero_dynamics_eigenvalue: 0.44515887931075415
  impact_friction_ratio: 0.31914357546630751
  liftoff_velocity: 0.23172750176571888
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2539.57
  max_constraint_violation: 1.47027e-06
  feasible: true
  evaluations: 2618
  seconds: 0.56838
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.47027e-06
  constraint.eigenvalue: -0.454841
  constraint.phase_velocity: -1.52837
  constraint.torque_q31: -0.79066
  constraint.torque_q32: -0.943668
  constraint.torque_q41: -0.931915
  constraint.torque_q42: -0.992723
  constraint.normal_force: -0.516067
  constraint.friction+: 1.25552e-07
  constraint.friction-: -0.292409
  constraint.torso: 5.4193e-09
  constraint.clearance: -4.27721e-09
  constraint.corner_current_back: -2.79821
  constraint.corner_target_near: 2.65588e-10
  constraint.clearance_mid: -2.42596
  constraint.swing_descent: -7.43942
  constraint.impact_friction+: -0.780366
  constraint.impact_friction-: -0.172295
  constraint.liftoff: -0.169561
