format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.64942184887698085
  theta_minus: 0.014090304196525572
bezier:
  degree: 5
  coefficients:
    q31: [-1.1042516483631724, -2.6582886061712947, 0.32258953693777154, -0.9212053661166929, 0.42601672832499476, -0.2407412121066724]
    q32: [-0.2407412121066724, -2.0803423545882156, -0.14658986750158717, -1.4461667675177561, -1.4999999999927578, -1.1042516483631724]
    q41: [0.86697703467206189, 1.2811985523680889, 1.4409076362631446e-11, 0.0099427274851410022, 0, 0.4669804683060747]
    q42: [0.4669804683060747, 1.4824822555407022, 1.8, 1.8, 1.8, 0.86697703467206189]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999996
  step_height: 0.20000000000000001
  step_duration: 663512.15307350759
  speed: 6.7820912987881087e-07
  max_abs_torque: 47.4903637925119
  min_normal_force_mg: 0.37640700281123374
  max_friction_ratio: 0.70100428815663962
  swing_clearance_mid: 0.22413107045830133
  cost_of_transport: 0.60762017746269237
  torque_cost: 1599661131.0311463
  zero_dynamics_eigenvalue: 0.36717086925375408
  impact_friction_ratio: 0.12341938652752792
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 113700
  max_constraint_violation: 50.1598
  feasible: false
  evaluations: 1014
  seconds: 0.197466
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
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
  constraint.periodicity: -0.81925
  constraint.eigenvalue: -0.532829
  constraint.phase_velocity: -14.091
  constraint.torque_q31: 50.1598
  constraint.torque_q32: 3.97566
  constraint.torque_q41: 2.79153
  constraint.torque_q42: -0.153169
  constraint.normal_force: 6.11771
  constraint.friction+: 4.51006
  constraint.friction-: 1.88305
  constraint.torso: -0.137896
  constraint.reach: -0.370821
  constraint.clearance: 1.95093e-05
  constraint.corner_current_back: -4.97144
  constraint.corner_target_near: -1.58457
  constraint.clearance_mid: -3.48262
  constraint.swing_descent: -28.158
  constraint.impact_friction+: -0.618725
  constraint.impact_friction-: -0.373745
  constraint.liftoff: -0.321006
  constraint.speed_min: -3.44245
