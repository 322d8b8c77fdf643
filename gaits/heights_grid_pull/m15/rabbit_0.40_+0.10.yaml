format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3198511735220953
  theta_minus: 0.22325445019816204
bezier:
  degree: 5
  coefficients:
    q31: [-1.1284724135604036, -1.6323071534781419, -0.79045968941409817, 0.1610048731636968, 0.13194071553979686, -0.21689524737337068]
    q32: [-0.21689524737337068, -0.79524468871542742, 1.4579807312137107, -1.3022355720158052, -1.4999970000014999, -1.1284724135604036]
    q41: [0.94719135713807245, 1.0975935014266049, 0, 8.0598996579509322e-17, 0, 0.21024827220452125]
    q42: [0.21024827220452125, 0.49559216450187266, 1.8, 0.85282962326692235, 1.8, 0.94719135713807245]
properties:
  dtheta_plus: 0.4439025425084997
  step_length: 0.40000000000000008
  step_height: 0.10000000000000001
  step_duration: 1.3333330457845909
  speed: 0.30000006469848106
  max_abs_torque: 115.73867201903511
  min_normal_force_mg: 1.1240517311959928
  max_friction_ratio: 0.35064874153500186
  swing_clearance_mid: 0.24737170819240764
  cost_of_transport: 0.73130155325270529
  torque_cost: 8841.6725844427783
  zero_dynamics_eigenvalue: 0.5437113946031914
  impact_friction_ratio: 0.15930728057119928
  liftoff_velocity: 0.11377354463512013
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8841.66
  max_constraint_violation: 3.86724e-06
  feasible: true
  evaluations: 4166
  seconds: 0.857223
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
  constraint.periodicity: 2.49057e-07
  constraint.eigenvalue: -0.356289
  constraint.phase_velocity: -0.978218
  constraint.torque_q31: -0.825055
  constraint.torque_q32: -0.745048
  constraint.torque_q41: -0.404647
  constraint.torque_q42: -0.964265
  constraint.normal_force: -0.924052
  constraint.friction+: -0.408688
  constraint.friction-: -0.276748
  constraint.torso: -2.30369e-07
  constraint.contact_pull: -0.812118
  constraint.reach: -1.07547e-05
  constraint.clearance: 3.36043e-07
  constraint.corner_current_back: -2.9125
  constraint.corner_target_near: -1.92068
  constraint.clearance_mid: -3.94743
  constraint.swing_descent: -21.2808
  constraint.touchdown_forward: -6.42533
  constraint.impact_friction+: -0.33645
  constraint.impact_friction-: -0.651097
  constraint.liftoff: -0.196909
  constraint.speed_min: 3.86724e-06
