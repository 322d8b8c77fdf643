format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18465720253257739
  theta_minus: 0.22210872034331863
bezier:
  degree: 5
  coefficients:
    q31: [-0.27629798994631716, -0.15815915112913526, -0.16718648154925797, 0.28428596442931703, -0.26195619237916384, -0.26928025518928012]
    q32: [-0.26928025518928012, -0.30522410679187439, -0.62686958449615271, -0.8136255964310225, -0.57172058194699271, -0.27629798994631716]
    q41: [0.21656354175215417, 0.031390245655179144, 0, 0.26405040384449574, 0.84122046231366887, 1.0160599179898722]
    q42: [1.0160599179898722, 1.1204932059112629, 1.216038459158451, 1.8, 0.67783547986783266, 0.21656354175215417]
properties:
  dtheta_plus: 0.56524002999973022
  step_length: 0.29999999999999999
  step_height: -0.10000000000000001
  step_duration: 0.9999906751618084
  speed: 0.30000279747754349
  max_abs_torque: 57.488926978320976
  min_normal_force_mg: 0.89759490311321788
  max_friction_ratio: 0.42368615967480877
  swing_clearance_mid: 0.14774406421234321
  cost_of_transport: 0.51439686941816487
  torque_cost: 2780.051174586958
  zero_dynamics_eigenvalue: 0.52608157929938837
  impact_friction_ratio: 0.085842728509608696
  liftoff_velocity: 0.3520368015936754
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2780.05
  max_constraint_violation: 3.10455e-06
  feasible: true
  evaluations: 3111
  seconds: 0.750009
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: 1.9817e-06
  constraint.eigenvalue: -0.373918
  constraint.phase_velocity: -0.940941
  constraint.torque_q31: -0.891664
  constraint.torque_q32: -0.985855
  constraint.torque_q41: -0.853659
  constraint.torque_q42: -0.998473
  constraint.normal_force: -0.698712
  constraint.friction+: -0.0768648
  constraint.friction-: -0.441982
  constraint.torso: -0.833145
  constraint.contact_pull: 3.10455e-06
  constraint.reach: -0.4
  constraint.clearance: -1.6081e-07
  constraint.corner_previous_front: -1.0329e-07
  constraint.corner_current_front: -2.58301
  constraint.clearance_mid: -1.95488
  constraint.swing_descent: -8.2137
  constraint.touchdown_forward: 2.9304e-06
  constraint.impact_friction+: -0.583696
  constraint.impact_friction-: -0.41264
  constraint.liftoff: -0.31736
  constraint.speed_min: -9.11137e-07
