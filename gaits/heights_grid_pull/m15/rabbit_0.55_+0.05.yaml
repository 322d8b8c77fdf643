format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40665544761403127
  theta_minus: 0.30929876950291912
bezier:
  degree: 5
  coefficients:
    q31: [-1.0875072418279725, -1.3563059309364141, -0.57219139287400034, 0.44683642147520569, -0.23807919009397824, -0.14465229684765518]
    q32: [-0.14465229684765518, -0.30890131580551655, -0.10338584051893535, -1.0602585617777522, -1.5, -1.0875072418279725]
    q41: [0.50100749677016698, 0.87012207028520216, 0, 4.1795146716368942e-17, 1.6940658945086007e-18, 0.047206041043433213]
    q42: [0.047206041043433213, 0.20082936640273338, 1.8, 1.6325256194381665, 1.0155025962323685, 0.50100749677016698]
properties:
  dtheta_plus: 0.8422621599689879
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.305996664629631
  speed: 0.42113430676790825
  max_abs_torque: 74.103336419429993
  min_normal_force_mg: 0.95251950521172579
  max_friction_ratio: 0.49999997258449769
  swing_clearance_mid: 0.16286398384705597
  cost_of_transport: 0.35293292588268338
  torque_cost: 2828.6444598277189
  zero_dynamics_eigenvalue: 0.50894396044235779
  impact_friction_ratio: 0.16339082264862009
  liftoff_velocity: 0.2690642629558217
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2828.64
  max_constraint_violation: 2.28016e-06
  feasible: true
  evaluations: 3774
  seconds: 0.93154
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.28016e-06
  constraint.eigenvalue: -0.391056
  constraint.phase_velocity: -1.27473
  constraint.torque_q31: -0.757124
  constraint.torque_q32: -0.905618
  constraint.torque_q41: -0.928964
  constraint.torque_q42: -0.985945
  constraint.normal_force: -0.752519
  constraint.friction+: 5.20045e-07
  constraint.friction-: -0.302543
  constraint.torso: -0.161928
  constraint.contact_pull: -0.0298448
  constraint.reach: -0.4
  constraint.clearance: 6.61275e-09
  constraint.corner_current_back: -2.86533
  constraint.corner_target_near: -0.88897
  constraint.clearance_mid: -2.25728
  constraint.swing_descent: -8.62002
  constraint.touchdown_forward: 2.60771e-07
  constraint.impact_friction+: -0.654709
  constraint.impact_friction-: -0.332204
  constraint.liftoff: -0.197543
  constraint.speed_min: -0.403809
