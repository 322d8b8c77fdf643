format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29929191433462687
  theta_minus: 0.1884181919697501
bezier:
  degree: 5
  coefficients:
    q31: [-1.1695520050206476, -1.8631360485655604, -0.58487690324322028, 0.059871289808018008, 0.077075001435958454, -0.40285022731930731]
    q32: [-0.40285022731930731, -1.28947267322825, 0.016482705759253532, -1.5, -1.4999999999999998, -1.1695520050206476]
    q41: [1.0427442652673058, 1.3822602595589959, 0, 0.27244775088344558, 2.0000000000004848e-06, 0.48476092247337921]
    q42: [0.48476092247337921, 1.2426074277690315, 1.8, 1.7940547461885219, 1.8, 1.0427442652673058]
properties:
  dtheta_plus: 0.34686453596436356
  step_length: 0.34999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.1666487786180311
  speed: 0.30000459985446265
  max_abs_torque: 70.216429990690273
  min_normal_force_mg: 0.43514416269842043
  max_friction_ratio: 0.23710857415232922
  swing_clearance_mid: 0.2478078772179666
  cost_of_transport: 0.75839469163039919
  torque_cost: 5425.1400231773723
  zero_dynamics_eigenvalue: 0.40232157369133126
  impact_friction_ratio: 0.22105088905571693
  liftoff_velocity: 0.15405271043717911
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5425.1
  max_constraint_violation: 6.17501e-06
  feasible: true
  evaluations: 4267
  seconds: 0.701101
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 2.67796e-06
  constraint.eigenvalue: -0.497678
  constraint.phase_velocity: -2.00786
  constraint.torque_q31: -0.895586
  constraint.torque_q32: -0.971689
  constraint.torque_q41: -0.780874
  constraint.torque_q42: -0.994157
  constraint.normal_force: -0.235145
  constraint.friction+: -0.250305
  constraint.friction-: -0.18484
  constraint.torso: 1.5514e-07
  constraint.reach: 3.30349e-06
  constraint.clearance: 7.15199e-07
  constraint.corner_current_back: -4.71756
  constraint.corner_target_near: -2.85571
  constraint.clearance_mid: -3.95616
  constraint.swing_descent: -25.9369
  constraint.impact_friction+: -0.272374
  constraint.impact_friction-: -0.704055
  constraint.liftoff: -0.265529
  constraint.speed_min: 6.17501e-06
