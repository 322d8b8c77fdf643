format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27053628357645365
  theta_minus: 0.30261082488768259
bezier:
  degree: 5
  coefficients:
    q31: [-0.6267083752931556, -0.51987330328112258, -0.265053122440916, 0.022337588165151731, -0.06338836384695308, 0.057215873695368707]
    q32: [0.057215873695368707, 0.071135537108881375, -0.050995592569946437, -0.48731027828473711, -0.91550264801341041, -0.6267083752931556]
    q41: [0.28085293654369914, 0.2588073281028096, 5.1555057381327016e-18, 0.0080265027540332937, 7.4752245781968107e-18, 0.059298655494923032]
    q42: [0.059298655494923032, 0.18910890672678604, 0.77517324921810749, 0.85025327135661233, 0.99901620247275535, 0.28085293654369914]
properties:
  dtheta_plus: 1.0067574292646964
  step_length: 0.44999999999999996
  step_duration: 0.86069088216233613
  speed: 0.52283579311245076
  max_abs_torque: 24.973832536945089
  min_normal_force_mg: 0.55042413705042603
  max_friction_ratio: 0.49700396628268062
  swing_clearance_mid: 0.064907190196549724
  cost_of_transport: 0.10991360966587278
  torque_cost: 229.31815916130668
  zero_dynamics_eigenvalue: 0.61178017165989873
  impact_friction_ratio: 0.4253225942975648
  liftoff_velocity: 0.44083713638339089
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 229.317
  max_constraint_violation: 3.16218e-06
  feasible: true
  evaluations: 2040
  seconds: 0.314496
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.16218e-06
  constraint.eigenvalue: -0.28822
  constraint.phase_velocity: -4.15535
  constraint.torque_q31: -0.97228
  constraint.torque_q32: -0.984363
  constraint.torque_q41: -0.991332
  constraint.torque_q42: -0.982728
  constraint.normal_force: -0.350423
  constraint.friction+: -0.00164845
  constraint.friction-: -0.261766
  constraint.torso: -0.631535
  constraint.reach: -0.4
  constraint.clearance: -0.00728942
  constraint.clearance_mid: -0.298144
  constraint.swing_descent: -2.86568
  constraint.impact_friction+: -0.851504
  constraint.impact_friction-: -0.0687199
  constraint.liftoff: -0.312277
  constraint.speed_min: -0.742808
