format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36516410751894368
  theta_minus: 0.2109891642477143
bezier:
  degree: 5
  coefficients:
    q31: [-1.2275047312622558, -1.9556526668225149, -0.89108949880954325, 0.42734956646761751, 0.30190234481318795, -0.25091756456833891]
    q32: [-0.25091756456833891, -1.0602796422505714, 1.5, -1.0128483700105579, -1.4999999989350599, -1.2275047312622558]
    q41: [1.2000012, 1.5308614789378832, 0, 0, 5.6177062203455197e-09, 0.39913341014548198]
    q42: [0.39913341014548198, 0.92608031085515508, 1.7999999997736238, 1.8, 1.7999999999239524, 1.2000012]
properties:
  dtheta_plus: 0.29351991947042877
  step_length: 0.39999999999999991
  step_height: 0.14999999999999999
  step_duration: 463803.94245473552
  speed: 8.6243337622995202e-07
  max_abs_torque: 112.37299859512763
  min_normal_force_mg: 1.0941288858571006
  max_friction_ratio: 0.29154151754278962
  swing_clearance_mid: 0.3757649705446926
  cost_of_transport: 1.068942621224509
  torque_cost: 2774260820.860383
  zero_dynamics_eigenvalue: 0.44956754119417652
  impact_friction_ratio: 0.30094095615821009
  liftoff_velocity: 0.050728175639741413
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 21335.3
  max_constraint_violation: 0.309458
  feasible: false
  evaluations: 1797
  seconds: 0.312458
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.309458
  constraint.eigenvalue: -0.450432
  constraint.phase_velocity: -0.578461
  constraint.torque_q31: -2.47305e-05
  constraint.torque_q32: -0.607255
  constraint.torque_q41: 2.21323e-05
  constraint.torque_q42: -0.967321
  constraint.normal_force: -0.432869
  constraint.friction+: -1.03056e-05
  constraint.friction-: -0.110649
  constraint.torso: 0.00316848
  constraint.reach: 1.00495e-06
  constraint.clearance: 0.0540045
  constraint.corner_current_back: -4.94109
  constraint.corner_target_near: -2.0692
  constraint.clearance_mid: -6.5153
  constraint.swing_descent: -23.3361
  constraint.impact_friction+: -0.190615
  constraint.impact_friction-: -0.766963
  constraint.liftoff: -0.127483
  constraint.speed_min: 0.000431308
