format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40976315253225759
  theta_minus: 0.30388125075956085
bezier:
  degree: 5
  coefficients:
    q31: [-1.2515925334168863, -2.0812707030937196, -0.86957090348398458, 0.80074058434238915, 0.47334109325520163, -0.080450950306447278]
    q32: [-0.080450950306447278, -0.89078696788296829, 1.4999999999802849, -0.75146445556380936, -1.5, -1.2515925334168863]
    q41: [1.2, 1.5813805160001453, 3.2572714206099455e-11, 0.11359349172710825, 1.262565386135183e-10, 0.28500564036275849]
    q42: [0.28500564036275849, 0.66463257750091176, 1.8, 1.7999999999963023, 1.7999999999585929, 1.2]
properties:
  dtheta_plus: 0.45755882395717212
  step_length: 0.49999999999999989
  step_height: 0.14999999999999999
  step_duration: 418672.42715176463
  speed: 1.1942510840790451e-06
  max_abs_torque: 137.86963258530523
  min_normal_force_mg: 1.1103404930825562
  max_friction_ratio: 0.36250714751145413
  swing_clearance_mid: 0.35013072033437515
  cost_of_transport: 1.1475172508075879
  torque_cost: 2853513640.8571277
  zero_dynamics_eigenvalue: 0.4384757326469802
  impact_friction_ratio: 0.26226622094326346
  liftoff_velocity: 0.055496067610856403
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 22029
  max_constraint_violation: 0.15787
  feasible: false
  evaluations: 1604
  seconds: 0.300987
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.11836
  constraint.eigenvalue: -0.461524
  constraint.phase_velocity: 0.15787
  constraint.torque_q31: 0.0103331
  constraint.torque_q32: -0.604567
  constraint.torque_q41: 0.000139959
  constraint.torque_q42: -0.974384
  constraint.normal_force: -0.233801
  constraint.friction+: 0.0026879
  constraint.friction-: 0.00649283
  constraint.torso: 0.0103905
  constraint.reach: 1.75857e-09
  constraint.clearance: 0.0230977
  constraint.corner_current_back: -4.83673
  constraint.corner_target_near: -2.32848
  constraint.clearance_mid: -6.00261
  constraint.swing_descent: -20.42
  constraint.impact_friction+: -0.229957
  constraint.impact_friction-: -0.73733
  constraint.liftoff: -0.091799
  constraint.speed_min: -0.0238672
