format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55901552465785653
  theta_minus: -0.015121077261739002
bezier:
  degree: 5
  coefficients:
    q31: [-1.2139577312344123, -2.1384086877438473, -0.36060051622979816, 0.42161792837649431, 0.29305648372018178, -0.35331870408972293]
    q32: [-0.35331870408972293, -1.4434274999102934, 0.060898739321076506, -1.3330316311959736, -1.5, -1.2139577312344123]
    q41: [1.0994659261266473, 1.4209247998309202, 0, 0, 0, 0.46597676662950349]
    q42: [0.46597676662950349, 1.1460174546667332, 1.8, 1.8, 1.7999999999693248, 1.0994659261266473]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999981
  step_height: 0.20000000000000001
  step_duration: 543894.44739611587
  speed: 6.4350721298152248e-07
  max_abs_torque: 272.92796548050688
  min_normal_force_mg: -0.69983208814464271
  max_friction_ratio: 4217.4405701235664
  swing_clearance_mid: 0.22300028285258428
  cost_of_transport: 2.7858407938411398
  torque_cost: 26315350489.365356
  zero_dynamics_eigenvalue: 0.41701237655309281
  impact_friction_ratio: 0.066574585033848083
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.58867e+10
  max_constraint_violation: 541.561
  feasible: false
  evaluations: 938
  seconds: 0.181818
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.4728
  constraint.eigenvalue: -0.482988
  constraint.phase_velocity: 541.561
  constraint.torque_q31: 2.18525
  constraint.torque_q32: 0.00912892
  constraint.torque_q41: -0.448483
  constraint.torque_q42: -0.97087
  constraint.normal_force: 0.894772
  constraint.friction+: -0.127722
  constraint.friction-: 1.07674
  constraint.torso: -0.306206
  constraint.reach: 1.68679e-05
  constraint.clearance: 0.203505
  constraint.corner_current_back: -4.85721
  constraint.corner_target_near: -3.11211
  constraint.clearance_mid: -3.46001
  constraint.swing_descent: -29.4778
  constraint.impact_friction+: -0.432468
  constraint.impact_friction-: -0.565323
  constraint.liftoff: -0.257383
  constraint.speed_min: 0.999998
