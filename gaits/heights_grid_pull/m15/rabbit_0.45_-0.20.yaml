format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18258847945451162
  theta_minus: 0.48006525067590716
bezier:
  degree: 5
  coefficients:
    q31: [0.027264445359229894, -0.28210094103706046, 0.38959128439564294, -0.027661453794361128, 0.35823237185151297, 0.14199885418474095]
    q32: [0.14199885418474095, -0.59222641836873713, -0.89659747249773125, -1.097855069361855, -0.11222643085755643, 0.027264445359229894]
    q41: [0.10416135739018428, -0.38923413987902122, 0.32435844378311085, 0.80253456757693353, 0.89152145435202879, 1.2]
    q42: [1.2, 1.5318815355695143, 1.7715673984091036, 1.8, 0.65125643919534215, 0.10416135739018428]
properties:
  dtheta_plus: 0.35777437241466115
  step_length: 0.44999999999999996
  step_height: -0.20000000000000001
  step_duration: 1.4113883882158864
  speed: 0.31883498812742661
  max_abs_torque: 109.94490873623501
  min_normal_force_mg: 1.0429992584648942
  max_friction_ratio: 0.14991930717066679
  swing_clearance_mid: 0.19464511168708432
  cost_of_transport: 0.65390864907705815
  torque_cost: 6319.1690614562776
  zero_dynamics_eigenvalue: 0.39809042802505651
  impact_friction_ratio: 0.13225145846790393
  liftoff_velocity: 0.35769167425010151
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6319.16
  max_constraint_violation: 3.83868e-06
  feasible: true
  evaluations: 5117
  seconds: 1.02028
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.30459e-06
  constraint.eigenvalue: -0.50191
  constraint.phase_velocity: -0.000137365
  constraint.torque_q31: -0.765649
  constraint.torque_q32: -0.982468
  constraint.torque_q41: -0.46344
  constraint.torque_q42: -0.997999
  constraint.normal_force: -0.843893
  constraint.friction+: -0.401976
  constraint.friction-: -0.514717
  constraint.torso: -0.453614
  constraint.contact_pull: 3.83868e-06
  constraint.reach: -0.4
  constraint.clearance: 7.02555e-09
  constraint.corner_previous_front: 2.78292e-07
  constraint.corner_current_front: -4.2023
  constraint.clearance_mid: -2.8929
  constraint.swing_descent: -8.21934
  constraint.touchdown_forward: -6.14251e-10
  constraint.impact_friction+: -0.626794
  constraint.impact_friction-: -0.364574
  constraint.liftoff: -0.251862
  constraint.speed_min: -0.0628122
