format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50265917389560111
  theta_minus: -0.02322886654156972
bezier:
  degree: 5
  coefficients:
    q31: [-1.437182820241071, -2.1215845853524167, -0.47286933638483591, -0.32718944183099097, -0.078244554968644395, -0.5884469046722014]
    q32: [-0.5884469046722014, -1.3947793185878905, 0.22691383651429115, -1.4999999898399403, -1.5, -1.437182820241071]
    q41: [1.2000012, 1.5672937442529629, 3.5964937625254656e-14, 0, 0, 0.46138998357032307]
    q42: [0.46138998357032307, 1.1209552947653718, 1.7999999999999903, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999993
  step_height: 0.20000000000000001
  step_duration: 479430.30735403235
  speed: 6.2574266874302289e-07
  max_abs_torque: 86.049945763975884
  min_normal_force_mg: 0.10236719672438377
  max_friction_ratio: 0.84150709638916987
  swing_clearance_mid: 0.22234483547285663
  cost_of_transport: 1.1002049745436326
  torque_cost: 4057844286.6868258
  zero_dynamics_eigenvalue: 0.43037785383219723
  impact_friction_ratio: 0.056586979589382358
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.55879e+09
  max_constraint_violation: 73.2147
  feasible: false
  evaluations: 68
  seconds: 0.0259456
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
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
  constraint.periodicity: -1.75277
  constraint.eigenvalue: -0.469622
  constraint.phase_velocity: 73.2147
  constraint.torque_q31: -0.739758
  constraint.torque_q32: -0.946086
  constraint.torque_q41: -0.450928
  constraint.torque_q42: -0.994549
  constraint.normal_force: 0.0976328
  constraint.friction+: -0.113332
  constraint.friction-: 0.0572862
  constraint.torso: -0.102459
  constraint.reach: -0.4
  constraint.clearance: 0.293715
  constraint.corner_current_back: -4.93778
  constraint.corner_target_near: -0.555247
  constraint.clearance_mid: -3.4469
  constraint.swing_descent: -20.1886
  constraint.impact_friction+: -0.555698
  constraint.impact_friction-: -0.442705
  constraint.liftoff: -0.113757
  constraint.speed_min: 0.999998
