format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40595792995371982
  theta_minus: 0.30627898318658964
bezier:
  degree: 5
  coefficients:
    q31: [-1.2857970111690167, -2.0018536569548893, -0.9824046055217639, 0.43952077016041247, 0.39783080469453624, -0.1007867682473042]
    q32: [-0.1007867682473042, -0.79935649542736487, 1.5, -1.0579461601697668, -1.4999999999705202, -1.2857970111690167]
    q41: [1.2000012, 1.5381850817753713, 0, 1.1440737991230443, 5.1253344233656573e-11, 0.25445454043719373]
    q42: [0.25445454043719373, 0.57798954601299357, 1.7999999999960863, 1.7999999999987615, 1.7999999999961884, 1.2000012]
properties:
  dtheta_plus: 0.54281400862896956
  step_length: 0.49999999999999994
  step_height: 0.14999999999999999
  step_duration: 371551.22380036919
  speed: 1.3457094687666672e-06
  max_abs_torque: 139.98531350594209
  min_normal_force_mg: 0.75052422003898733
  max_friction_ratio: 0.46327339218903507
  swing_clearance_mid: 0.2840415269691422
  cost_of_transport: 1.1054845264721502
  torque_cost: 4480299369.1806831
  zero_dynamics_eigenvalue: 0.42181814651019461
  impact_friction_ratio: 0.22831665370776452
  liftoff_velocity: 0.072928802127192216
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19749.9
  max_constraint_violation: 0.0912492
  feasible: false
  evaluations: 1169
  seconds: 0.297854
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0912492
  constraint.eigenvalue: -0.478182
  constraint.phase_velocity: 7.85608e-05
  constraint.torque_q31: -0.0236825
  constraint.torque_q32: -0.616603
  constraint.torque_q41: 0.0330735
  constraint.torque_q42: -0.95505
  constraint.normal_force: -0.4845
  constraint.friction+: 0.0052666
  constraint.friction-: 0.0210743
  constraint.torso: 0.0216672
  constraint.contact_pull: 0.0538404
  constraint.reach: 6.1762e-07
  constraint.clearance: 0.0145845
  constraint.corner_current_back: -4.24355
  constraint.corner_target_near: -2.47404
  constraint.clearance_mid: -4.68083
  constraint.swing_descent: -18.8321
  constraint.touchdown_forward: -7.17844
  constraint.impact_friction+: -0.264867
  constraint.impact_friction-: -0.710045
  constraint.liftoff: -0.106661
  constraint.speed_min: -0.0773821
