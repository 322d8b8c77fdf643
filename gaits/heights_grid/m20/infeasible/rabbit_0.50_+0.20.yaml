format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5983255103508418
  theta_minus: 0.11966481194176402
bezier:
  degree: 5
  coefficients:
    q31: [-1.4144408996935132, -2.2831593778085528, -0.66940788686286123, 0.2953452819526064, 0.14146390787896682, -0.2844237647604102]
    q32: [-0.2844237647604102, -1.0634424009001913, 1.4324670046910575, -1.4874607779942444, -1.4999999941600957, -1.4144408996935132]
    q41: [0.91176660009566302, 1.2432697752605055, 0, 8.469384048248596e-12, 2.302562307487932e-11, 0.087712974814668859]
    q42: [0.087712974814668859, 0.24827904817604665, 1.8, 1.8, 1.8, 0.91176660009566302]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999994
  step_height: 0.20000000000000001
  step_duration: 717990.32229260413
  speed: 6.9638821649219088e-07
  max_abs_torque: 94.327538441269297
  min_normal_force_mg: 0.68488709246569002
  max_friction_ratio: 0.72497760411477952
  swing_clearance_mid: 0.23188621896226252
  cost_of_transport: 1.1774147780232258
  torque_cost: 6709865191.6514425
  zero_dynamics_eigenvalue: 0.44924243503293848
  impact_friction_ratio: 0.26303436096605537
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.77079e+09
  max_constraint_violation: 139.801
  feasible: false
  evaluations: 539
  seconds: 0.104754
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -1.06409
  constraint.eigenvalue: -0.450758
  constraint.phase_velocity: 139.801
  constraint.torque_q31: -0.556788
  constraint.torque_q32: -0.755141
  constraint.torque_q41: -0.622925
  constraint.torque_q42: -0.975556
  constraint.normal_force: -0.489022
  constraint.friction+: -0.51619
  constraint.friction-: 0.173711
  constraint.torso: 0.119807
  constraint.clearance: 0.237886
  constraint.corner_current_back: -4.49607
  constraint.corner_target_near: -0.504975
  constraint.clearance_mid: -3.63772
  constraint.swing_descent: -13.7683
  constraint.impact_friction+: -0.737934
  constraint.impact_friction-: -0.22917
  constraint.liftoff: -0.134217
  constraint.speed_min: 0.999997
