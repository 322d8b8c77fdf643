format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17437498026105608
  theta_minus: 0.20499060771656794
bezier:
  degree: 5
  coefficients:
    q31: [-0.31677532155294663, -0.064383701935596283, 0.021693336733561674, 0.0068194989023756406, 0.055315061747123147, 0.11962201433783623]
    q32: [0.11962201433783623, 0.10501119288667807, -0.31342551821513903, -0.86404127436883604, -0.7487880686875904, -0.31677532155294663]
    q41: [0.26239524517782631, -0.033702769930683218, 0, 1.4555703777630465e-16, 0, 0.14833174935150861]
    q42: [0.14833174935150861, 0.36100817033674015, 1.8, 1.8, 1.2606151686129332, 0.26239524517782631]
properties:
  dtheta_plus: 0.79152806772175011
  step_length: 0.29999999999999993
  step_duration: 0.79667220580670128
  speed: 0.37656641942996283
  max_abs_torque: 24.224796228535077
  min_normal_force_mg: 0.91030670581115081
  max_friction_ratio: 0.29254887482638109
  swing_clearance_mid: 0.20209367215902227
  cost_of_transport: 0.21434140256773201
  torque_cost: 161.03027486872762
  zero_dynamics_eigenvalue: 0.71555804288066605
  impact_friction_ratio: 0.26603549157989592
  liftoff_velocity: 0.43965970192776427
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 161.03
  max_constraint_violation: 3.64428e-07
  feasible: true
  evaluations: 532
  seconds: 0.0834147
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 3.57191e-07
  constraint.eigenvalue: -0.184442
  constraint.phase_velocity: -1.57711
  constraint.torque_q31: -0.994518
  constraint.torque_q32: -0.996385
  constraint.torque_q41: -0.998757
  constraint.torque_q42: -0.973918
  constraint.normal_force: -0.710307
  constraint.friction+: -0.22406
  constraint.friction-: -0.385985
  constraint.torso: -0.931613
  constraint.reach: -0.4
  constraint.clearance: 3.64428e-07
  constraint.clearance_mid: -3.04187
  constraint.swing_descent: -5.61933
  constraint.impact_friction+: -0.740286
  constraint.impact_friction-: -0.2261
  constraint.liftoff: -0.407808
  constraint.speed_min: -0.25522
