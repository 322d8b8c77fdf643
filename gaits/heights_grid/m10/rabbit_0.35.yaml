format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20314955907403368
  theta_minus: 0.24014154743595773
bezier:
  degree: 5
  coefficients:
    q31: [-0.36936605641498338, -0.13840251958469935, -0.040064159753793599, 0.059983890740782815, 0.066733544557045429, 0.16626417194713458]
    q32: [0.16626417194713458, 0.18831637073120511, -0.16259911168038357, -0.78667060859408044, -0.764730850857405, -0.36936605641498338]
    q41: [0.27229745574760061, 0.025730506300796624, 1.0383385883136316e-19, 8.796632560334149e-17, 2.9475291090779822e-18, 0.087619212043347494]
    q42: [0.087619212043347494, 0.22906652648736914, 1.4113432811462205, 1.8, 1.2138808934231802, 0.27229745574760061]
properties:
  dtheta_plus: 0.88393840975498617
  step_length: 0.34999999999999998
  step_duration: 0.82710384145861771
  speed: 0.42316331088822712
  max_abs_torque: 17.658634901200848
  min_normal_force_mg: 0.8574711741137071
  max_friction_ratio: 0.32265295183986464
  swing_clearance_mid: 0.16891462788955036
  cost_of_transport: 0.15935867060935163
  torque_cost: 141.89558179346255
  zero_dynamics_eigenvalue: 0.69869373516664046
  impact_friction_ratio: 0.33228500394334554
  liftoff_velocity: 0.43584872154448184
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 141.894
  max_constraint_violation: 5.11934e-06
  feasible: true
  evaluations: 565
  seconds: 0.0855567
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -5.11934e-06
  constraint.eigenvalue: -0.201306
  constraint.phase_velocity: -2.30686
  constraint.torque_q31: -0.990578
  constraint.torque_q32: -0.994563
  constraint.torque_q41: -0.997547
  constraint.torque_q42: -0.986141
  constraint.normal_force: -0.657465
  constraint.friction+: -0.170402
  constraint.friction-: -0.322414
  constraint.torso: -0.921323
  constraint.reach: -0.4
  constraint.clearance: -3.88127e-07
  constraint.clearance_mid: -2.37829
  constraint.swing_descent: -4.36969
  constraint.impact_friction+: -0.789823
  constraint.impact_friction-: -0.159158
  constraint.liftoff: -0.371084
  constraint.speed_min: -0.410576
