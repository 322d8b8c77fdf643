format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10781484842330062
  theta_minus: 0.45375180061009968
bezier:
  degree: 5
  coefficients:
    q31: [-0.0703627780096137, 0.14857533853213672, -0.078405198059709316, 0.2068563721406276, 0.1130518721693569, 0.088971264631737837]
    q32: [0.088971264631737837, -0.027761639408454067, -0.8544893019536467, -0.55606013280411359, -0.35271147496721517, -0.0703627780096137]
    q41: [0.11755339580375794, -0.12164202141658061, 1.8668020513611092e-17, 0.19682468816523485, 0.6244057794739899, 0.92201860858785534]
    q42: [0.92201860858785534, 1.3009374799066289, 1.8, 1.8, 1.0164953350043708, 0.11755339580375794]
properties:
  dtheta_plus: 0.76957488273545338
  step_length: 0.39999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.64036602463533676
  speed: 0.62464275837835737
  max_abs_torque: 20.575590753109235
  min_normal_force_mg: 0.1981273098091452
  max_friction_ratio: 0.25355391521232667
  swing_clearance_mid: 0.22542756082712212
  cost_of_transport: 0.28206783893611553
  torque_cost: 205.86868408010972
  zero_dynamics_eigenvalue: 0.27896582038298445
  impact_friction_ratio: 0.16697611989554673
  liftoff_velocity: 0.70409451399011969
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 205.869
  max_constraint_violation: 2.11468e-06
  feasible: true
  evaluations: 748
  seconds: 0.119857
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: 2.58915e-07
  constraint.eigenvalue: -0.621034
  constraint.phase_velocity: -6.23804
  constraint.torque_q31: -0.996719
  constraint.torque_q32: -0.98699
  constraint.torque_q41: -0.98889
  constraint.torque_q42: -0.981184
  constraint.normal_force: 2.11468e-06
  constraint.friction+: -0.0854498
  constraint.friction-: -0.106869
  constraint.torso: -0.839619
  constraint.reach: -0.4
  constraint.clearance: -1.63765e-09
  constraint.corner_previous_front: -0.0892337
  constraint.corner_current_front: -3.63309
  constraint.clearance_mid: -3.50855
  constraint.swing_descent: -6.87472
  constraint.impact_friction+: -0.657868
  constraint.impact_friction-: -0.328476
  constraint.liftoff: -0.339476
  constraint.speed_min: -1.08214
