format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27649188893753263
  theta_minus: 0.17906091806710117
bezier:
  degree: 5
  coefficients:
    q31: [-0.86814019283659705, -0.83736609473943224, -0.41051298961527666, 0.23812797973841734, -0.19769307692125984, -0.20119777196200728]
    q32: [-0.20119777196200728, -0.40273789887346001, -0.52051459340255635, -1.2886667570085433, -1.4999970022995877, -0.86814019283659705]
    q41: [0.6142243747395999, 0.49733705729355626, 7.8609797093069887e-20, 5.8477416080499993e-15, 2.4432572264703347e-16, 0.19144514699968795]
    q42: [0.19144514699968795, 0.49946939511969402, 1.8, 1.7999999999999998, 1.8, 0.6142243747395999]
properties:
  dtheta_plus: 0.62275772091946691
  step_length: 0.34999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.0965990929413265
  speed: 0.31916860250287177
  max_abs_torque: 46.673586403448034
  min_normal_force_mg: 0.64533702338443588
  max_friction_ratio: 0.45714770111937364
  swing_clearance_mid: 0.21524754889605946
  cost_of_transport: 0.4231253457917728
  torque_cost: 1861.1620944207777
  zero_dynamics_eigenvalue: 0.55929329340800349
  impact_friction_ratio: 0.094238707013336878
  liftoff_velocity: 0.37085886175965971
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1861.16
  max_constraint_violation: 8.81728e-07
  feasible: true
  evaluations: 1260
  seconds: 0.314319
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: 8.81728e-07
  constraint.eigenvalue: -0.340707
  constraint.phase_velocity: -0.964083
  constraint.torque_q31: -0.903671
  constraint.torque_q32: -0.935533
  constraint.torque_q41: -0.912797
  constraint.torque_q42: -0.953447
  constraint.normal_force: -0.445338
  constraint.friction+: -0.0276546
  constraint.friction-: -0.440466
  constraint.torso: -0.461081
  constraint.clearance: 7.49663e-07
  constraint.corner_current_back: -4.01569
  constraint.corner_target_near: -0.825112
  constraint.clearance_mid: -3.30495
  constraint.swing_descent: -17.2139
  constraint.impact_friction+: -0.591617
  constraint.impact_friction-: -0.403971
  constraint.liftoff: -0.39278
  constraint.speed_min: -0.0638899
