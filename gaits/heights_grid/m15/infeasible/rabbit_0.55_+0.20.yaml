format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52889732873619022
  theta_minus: 0.27448453109642251
bezier:
  degree: 5
  coefficients:
    q31: [-1.5742048573072924, -2.1843301919022182, -0.19204655337478965, -0.43175402096306759, -0.6244252170366662, -0.17082299747467977]
    q32: [-0.17082299747467977, 0.32142154392249894, 1.4895228757775461, -1.5, -1.4999999999999141, -1.5742048573072924]
    q41: [1.2, 1.6237477575504944, 0, 0, 1.4205645861621801, 0]
    q42: [0, -1.7433815197822806, 1.8, 1.8, 1.7626938960051954, 1.2]
properties:
  dtheta_plus: 0.32151112271354948
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 747145.39547021512
  speed: 7.3613516637395341e-07
  max_abs_torque: 83.893955685867539
  min_normal_force_mg: 0.8876092517909282
  max_friction_ratio: 0.30898509735442992
  swing_clearance_mid: 0.2339302979499911
  cost_of_transport: 0.80149208983635256
  torque_cost: 3876060412.5959315
  zero_dynamics_eigenvalue: 0.41302492200490193
  impact_friction_ratio: 0.28728758270041349
  liftoff_velocity: 0.019650263535331822
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.04857e+09
  max_constraint_violation: 18.6589
  feasible: false
  evaluations: 710
  seconds: 0.127467
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.478662
  constraint.eigenvalue: -0.486975
  constraint.phase_velocity: 18.6589
  constraint.torque_q31: -0.563735
  constraint.torque_q32: -0.847418
  constraint.torque_q41: 4.99759e-05
  constraint.torque_q42: -0.959257
  constraint.normal_force: -0.0841206
  constraint.friction+: -0.284155
  constraint.friction-: 3.42321e-05
  constraint.torso: 1.71608e-05
  constraint.clearance: 0.09158
  constraint.corner_current_back: -3.66749
  constraint.corner_target_near: 0.0764004
  constraint.clearance_mid: -3.67861
  constraint.swing_descent: -9.27876
  constraint.impact_friction+: -0.756681
  constraint.impact_friction-: -0.204443
  constraint.liftoff: -0.049271
  constraint.speed_min: 0.999996
