format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.082280950719477691
  theta_minus: 0.44524670658505139
bezier:
  degree: 5
  coefficients:
    q31: [0.25848696407056115, -0.10818788850875527, 0.34046884437462321, 0.28285787765100823, 0.67749372481471126, 0.24524670658505154]
    q32: [0.24524670658505154, -1.0188537676669633, 1.5, 0.034185160063148971, 0.23913645292139138, 0.25848696407056115]
    q41: [0.11846417041992234, -1.1949526398897408, 0.39971288638127278, 0.66709851856264257, 0.82433685707225512, 1.2]
    q42: [1.2, 1.6178334992208847, 1.2330763578352826, 1.1803172089292304, 0.78764771469720851, 0.11846417041992234]
properties:
  dtheta_plus: 0.2587860296712759
  step_length: 0.35000000000000003
  step_height: -0.20000000000000001
  step_duration: 0.62731519634338595
  speed: 0.55793324000462052
  max_abs_torque: 254.11572617077772
  min_normal_force_mg: -1.1097289823794312
  max_friction_ratio: 34.282894414284861
  swing_clearance_mid: 0.25971839842877298
  cost_of_transport: 2.9518495426456637
  torque_cost: 44728.472066689115
  zero_dynamics_eigenvalue: 0.48377244260172791
  impact_friction_ratio: 0.030065458951612164
  liftoff_velocity: 0.35332634653736383
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.20.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18152.8
  max_constraint_violation: 2.37903
  feasible: false
  evaluations: 1047
  seconds: 0.329774
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: 0.307325
  constraint.eigenvalue: -0.416228
  constraint.phase_velocity: 0.000198775
  constraint.torque_q31: 0.00603904
  constraint.torque_q32: -0.688498
  constraint.torque_q41: -0.378536
  constraint.torque_q42: -0.964741
  constraint.normal_force: -0.152965
  constraint.friction+: 0.126376
  constraint.friction-: -0.100931
  constraint.torso: -0.110175
  constraint.contact_pull: 2.37903
  constraint.reach: -0.4
  constraint.clearance: 0.00434377
  constraint.corner_previous_front: -1.78883
  constraint.corner_current_front: 0.0186058
  constraint.clearance_mid: -4.19437
  constraint.swing_descent: -10.814
  constraint.touchdown_forward: 0.00280146
  constraint.impact_friction+: -0.529826
  constraint.impact_friction-: -0.469722
  constraint.liftoff: -0.353436
  constraint.speed_min: -0.140318
