format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38819108715707529
  theta_minus: 0.065699625756989455
bezier:
  degree: 5
  coefficients:
    q31: [-1.2813466007179317, -1.808276963411048, -0.23207068450144863, -0.89297608219187075, -0.22046151327492616, -0.53366323485066181]
    q32: [-0.53366323485066181, -1.2527197686944787, -1.3286516717016597, -1.4999999997964963, -1.5, -1.2813466007179317]
    q41: [1.2000012, 1.9314501748432824, 0.12539222064215683, 1.4048094990993694, 0, 0.61241589409358965]
    q42: [0.61241589409358965, 1.8700453157931931, 1.7999999999998739, 1.1358241775532074e-12, 1.7999999999998357, 1.2000012]
properties:
  dtheta_plus: 0.14805650378192761
  step_length: 0.30000000000000004
  step_height: 0.14999999999999999
  step_duration: 409258.42825356207
  speed: 7.3303316264052751e-07
  max_abs_torque: 72.372153911672925
  min_normal_force_mg: 0.43907012045287852
  max_friction_ratio: 0.58856061805258142
  swing_clearance_mid: 0.18619138625245857
  cost_of_transport: 0.98655708673067932
  torque_cost: 3512831027.4686575
  zero_dynamics_eigenvalue: 0.23622863212649234
  impact_friction_ratio: 0.066955317895449867
  liftoff_velocity: 0.047610433064554286
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 23915.3
  max_constraint_violation: 0.673057
  feasible: false
  evaluations: 3092
  seconds: 0.839523
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -0.670951
  constraint.eigenvalue: -0.663771
  constraint.phase_velocity: 0.20283
  constraint.torque_q31: 0.673057
  constraint.torque_q32: -0.396036
  constraint.torque_q41: -0.48882
  constraint.torque_q42: -0.957737
  constraint.normal_force: 0.601952
  constraint.friction+: 0.140762
  constraint.friction-: 0.622309
  constraint.torso: -0.419356
  constraint.clearance: 0.13931
  constraint.corner_current_back: -0.704021
  constraint.corner_target_near: -0.358801
  constraint.clearance_mid: -2.72383
  constraint.swing_descent: -21.8873
  constraint.impact_friction+: -0.565689
  constraint.impact_friction-: -0.432077
  constraint.liftoff: -0.149986
  constraint.speed_min: 0.171168
