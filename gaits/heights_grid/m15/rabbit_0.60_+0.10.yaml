format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43738145395165379
  theta_minus: 0.38494815881567052
bezier:
  degree: 5
  coefficients:
    q31: [-1.2813094875665252, -1.9678909651530065, -0.68085423892980657, 0.58438429850266804, 0.19419333367077277, -0.0064069858214428899]
    q32: [-0.0064069858214428899, -0.47660064076796788, 1.0714999939435297, -1.4915040543976521, -1.5, -1.2813094875665252]
    q41: [0.97032855904534365, 1.4905191138304281, 1.3598849270371775e-21, 0, 0, 0.065182781089827557]
    q42: [0.065182781089827557, 0.20561439749372221, 1.8, 1.6314978459907195, 1.8, 0.97032855904534365]
properties:
  dtheta_plus: 0.70992752985978369
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.4296427966037348
  speed: 0.41968525384478023
  max_abs_torque: 115.85670125690007
  min_normal_force_mg: 1.010196674508022
  max_friction_ratio: 0.41604483375989426
  swing_clearance_mid: 0.23763893915170309
  cost_of_transport: 0.61503902399575161
  torque_cost: 7212.7614214811501
  zero_dynamics_eigenvalue: 0.41151787472971951
  impact_friction_ratio: 0.11671020070161577
  liftoff_velocity: 0.088199114428310632
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7212.76
  max_constraint_violation: 1.65897e-06
  feasible: true
  evaluations: 4206
  seconds: 0.737185
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: -1.65897e-06
  constraint.eigenvalue: -0.488482
  constraint.phase_velocity: -1.51228
  constraint.torque_q31: -0.709764
  constraint.torque_q32: -0.800982
  constraint.torque_q41: -0.40726
  constraint.torque_q42: -0.972081
  constraint.normal_force: -0.810196
  constraint.friction+: -0.0848111
  constraint.friction-: -0.173965
  constraint.torso: 2.68026e-11
  constraint.clearance: -2.52992e-12
  constraint.corner_current_back: -4.04343
  constraint.corner_target_near: -0.865398
  constraint.clearance_mid: -3.75278
  constraint.swing_descent: -13.0596
  constraint.impact_friction+: -0.612552
  constraint.impact_friction-: -0.380706
  constraint.liftoff: -0.0838901
  constraint.speed_min: -0.398978
