format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11238178713969191
  theta_minus: 0.60566535925156495
bezier:
  degree: 5
  coefficients:
    q31: [-0.054829033158829144, 0.17774175626498617, 0.092180628645425089, 0.33942968933528272, 0.26497665137287163, 0.28850800679557242]
    q32: [0.28850800679557242, 0.2198717967346972, -0.49338351436389954, -0.3869807673793953, -0.34404552007287603, -0.054829033158829144]
    q41: [0.14635517784559135, -0.095568883165877194, 1.5057492945102884e-17, 0.2777315602365571, 0.65445977039154168, 0.8957753907193019]
    q42: [0.8957753907193019, 1.1736491319615086, 1.8, 1.8, 1.1829543459493468, 0.14635517784559135]
properties:
  dtheta_plus: 0.96471504695409227
  step_length: 0.49999999999999994
  step_height: -0.20000000000000001
  step_duration: 0.61568508397315591
  speed: 0.81210348117155318
  max_abs_torque: 35.198564869113923
  min_normal_force_mg: 0.19909557515732884
  max_friction_ratio: 0.30869466431198644
  swing_clearance_mid: 0.24075979669295799
  cost_of_transport: 0.26346346668907111
  torque_cost: 214.46547655844213
  zero_dynamics_eigenvalue: 0.25303304787447828
  impact_friction_ratio: 0.2070538543523531
  liftoff_velocity: 0.68150244596064213
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 214.465
  max_constraint_violation: 8.84727e-06
  feasible: true
  evaluations: 674
  seconds: 0.164748
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: -8.21521e-06
  constraint.eigenvalue: -0.646967
  constraint.phase_velocity: -13.5123
  constraint.torque_q31: -0.994864
  constraint.torque_q32: -0.989895
  constraint.torque_q41: -0.991668
  constraint.torque_q42: -0.944936
  constraint.normal_force: 8.84727e-06
  constraint.friction+: -0.0755458
  constraint.friction-: -0.102405
  constraint.torso: -0.781526
  constraint.clearance: -1.22065e-07
  constraint.corner_previous_front: -0.0315814
  constraint.corner_current_front: -3.74715
  constraint.clearance_mid: -3.8152
  constraint.swing_descent: -6.16499
  constraint.impact_friction+: -0.692368
  constraint.impact_friction-: -0.286862
  constraint.liftoff: -0.257036
  constraint.speed_min: -1.70703
