format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3622313157576591
  theta_minus: 0.27439532845320347
bezier:
  degree: 5
  coefficients:
    q31: [-1.1304909632898608, -1.8308928987251778, -1.2140342934467681, 0.87887856396093511, 0.61756043389980297, 0.023167811625646434]
    q32: [0.023167811625646434, -0.68036693333957321, 1.499999999994635, -1.4999999999992992, -1.4999999999987292, -1.1304909632898608]
    q41: [1.2000011999999824, 1.3978551603325842, 3.4423890362384935e-12, 2.3262890416120098e-14, 3.6965608904411286e-12, 0.16593693859069322]
    q42: [0.16593693859069322, 0.35197742513719199, 1.7999999999999976, 1.7999999999988514, 1.7842812570481013, 1.2000011999999824]
properties:
  dtheta_plus: 0.44366258576930889
  step_length: 0.45000000000000007
  step_height: 0.14999999999999999
  step_duration: 392587.37137886055
  speed: 1.1462416593266682e-06
  max_abs_torque: 156.45513619183632
  min_normal_force_mg: 1.0696090144134873
  max_friction_ratio: 0.60877766029019764
  swing_clearance_mid: 0.28770224897315799
  cost_of_transport: 1.6582519626841636
  torque_cost: 6412941052.9762154
  zero_dynamics_eigenvalue: 0.51992719750413297
  impact_friction_ratio: 0.42358339500021996
  liftoff_velocity: 0.067923218680397024
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 20834.3
  max_constraint_violation: 0.0995828
  feasible: false
  evaluations: 1441
  seconds: 0.850926
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -0.0995828
  constraint.eigenvalue: -0.380073
  constraint.phase_velocity: -0.174456
  constraint.torque_q31: 0.0905825
  constraint.torque_q32: -0.63383
  constraint.torque_q41: 0.093263
  constraint.torque_q42: -0.958328
  constraint.normal_force: -0.768611
  constraint.friction+: -0.202898
  constraint.friction-: 0.0298752
  constraint.torso: 0.0119439
  constraint.clearance: 0.0246676
  constraint.corner_current_back: -4.55407
  constraint.corner_target_near: -3.48395
  constraint.clearance_mid: -4.75404
  constraint.swing_descent: -24.4273
  constraint.impact_friction+: -0.0703644
  constraint.impact_friction-: -0.850435
  constraint.liftoff: -0.140377
  constraint.speed_min: 0.0803396
