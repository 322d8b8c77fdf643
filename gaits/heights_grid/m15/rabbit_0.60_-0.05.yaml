format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29929942180258984
  theta_minus: 0.47369108952777561
bezier:
  degree: 5
  coefficients:
    q31: [-0.46457370209440091, -0.36073681436822419, 0.025250121523727468, 0.025647832180962199, 0.15321934827986466, 0.37854805993451868]
    q32: [0.37854805993451868, 0.30092538175612599, 0.37772738037226949, -0.93503911082016788, -0.89727207942080667, -0.46457370209440091]
    q41: [0.16413751978555235, 0.085824838357112923, 1.078018831970548e-17, 0, 0, 0.023875018388444073]
    q42: [0.023875018388444073, 0.23853602813504268, 0.96000768169853601, 1.8, 1.2250323890870776, 0.16413751978555235]
properties:
  dtheta_plus: 1.0092856895678479
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 1.0095704713218725
  speed: 0.59431215258742176
  max_abs_torque: 24.017250310077511
  min_normal_force_mg: 0.64206407037065905
  max_friction_ratio: 0.50001018383094353
  swing_clearance_mid: 0.16179378689837026
  cost_of_transport: 0.15207326773944205
  torque_cost: 262.74213334227784
  zero_dynamics_eigenvalue: 0.45519416794761458
  impact_friction_ratio: 0.40342035051399439
  liftoff_velocity: 0.54422931452257739
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 262.743
  max_constraint_violation: 6.52795e-06
  feasible: true
  evaluations: 783
  seconds: 0.125174
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: 7.17101e-07
  constraint.eigenvalue: -0.444806
  constraint.phase_velocity: -4.32425
  constraint.torque_q31: -0.974422
  constraint.torque_q32: -0.990857
  constraint.torque_q41: -0.999147
  constraint.torque_q42: -0.986379
  constraint.normal_force: -0.442064
  constraint.friction+: 6.52795e-06
  constraint.friction-: -0.389228
  constraint.torso: -0.793348
  constraint.reach: -0.4
  constraint.clearance: 1.37561e-06
  constraint.corner_previous_front: -0.7106
  constraint.corner_current_front: -2.32779
  constraint.clearance_mid: -2.23588
  constraint.swing_descent: -2.06236
  constraint.impact_friction+: -0.837813
  constraint.impact_friction-: -0.0895659
  constraint.liftoff: -0.2724
  constraint.speed_min: -0.981036
