format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29733442683907579
  theta_minus: 0.63432259545349434
bezier:
  degree: 5
  coefficients:
    q31: [-0.11156510297827543, -0.82756932810678974, 0.55870735047820252, 0.50357442859444168, 0.43630829784822123, 0.32144587924412088]
    q32: [0.32144587924412088, -0.54022878941318386, -0.18870604060140586, -0.52548525504870736, 0.0028381187568844012, -0.11156510297827543]
    q41: [0.0066046960301805553, -0.096995555048175475, 9.8716131348772348e-18, 0.5413474294756847, 0.85431720753185592, 1.0038967761705282]
    q42: [1.0038967761705282, 1.0928961901483958, 1.7505519945794996, 1.2857084022789851, 0, 0.0066046960301805553]
properties:
  dtheta_plus: 0.54229249143459168
  step_length: 0.64999999999999991
  step_height: -0.20000000000000001
  step_duration: 1.6434921499023809
  speed: 0.39549930313850795
  max_abs_torque: 88.409846783736029
  min_normal_force_mg: 1.0102017383429427
  max_friction_ratio: 0.4500663402724549
  swing_clearance_mid: 0.10757116572111269
  cost_of_transport: 0.35306579845195624
  torque_cost: 4203.6210198937988
  zero_dynamics_eigenvalue: 0.44584938465045032
  impact_friction_ratio: 0.28354845325925637
  liftoff_velocity: 0.33330395386994172
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4203.58
  max_constraint_violation: 9.86953e-06
  feasible: true
  evaluations: 4302
  seconds: 1.09771
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -9.86953e-06
  constraint.eigenvalue: -0.454151
  constraint.phase_velocity: -0.17351
  constraint.torque_q31: -0.827101
  constraint.torque_q32: -0.987407
  constraint.torque_q41: -0.652998
  constraint.torque_q42: -0.994712
  constraint.normal_force: -0.810675
  constraint.friction+: -0.0525942
  constraint.friction-: -0.374977
  constraint.torso: -0.364498
  constraint.contact_pull: 8.17576e-06
  constraint.reach: -0.4
  constraint.clearance: -0.000838775
  constraint.corner_previous_front: -2.21761e-06
  constraint.corner_current_front: -2.34865
  constraint.clearance_mid: -1.15142
  constraint.swing_descent: -5.85054
  constraint.touchdown_forward: -3.25277e-06
  constraint.impact_friction+: -0.75383
  constraint.impact_friction-: -0.208242
  constraint.liftoff: -0.178241
  constraint.speed_min: -0.31864
