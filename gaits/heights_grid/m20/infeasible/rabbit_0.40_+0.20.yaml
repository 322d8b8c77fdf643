format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58046105690398164
  theta_minus: 0.011378566065429765
bezier:
  degree: 5
  coefficients:
    q31: [-1.3543440662998281, -2.2617536135118366, -0.77399693929124713, 0.17378275800224094, 0.20649897521802513, -0.38950876892491687]
    q32: [-0.38950876892491687, -1.3540993729964799, 1.5, -1.4508576237396087, -1.5, -1.3543440662998281]
    q41: [0.94215728585240877, 1.1219736710807728, 5.2600474540268061e-10, 1.2127818357215991e-08, 1.6887404754098445e-08, 0.19616593704140919]
    q42: [0.19616593704140919, 0.47722302903191183, 1.799999998937946, 1.7999999973153629, 1.7999999991295839, 0.94215728585240877]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000013
  step_height: 0.20000000000000001
  step_duration: 591839.62296941259
  speed: 6.7585877064650828e-07
  max_abs_torque: 294.7208076080625
  min_normal_force_mg: -0.14539034811786927
  max_friction_ratio: 1071.4649031684598
  swing_clearance_mid: 0.2396047184278717
  cost_of_transport: 2.8524612988995499
  torque_cost: 30396635002.797298
  zero_dynamics_eigenvalue: 0.49865676482574295
  impact_friction_ratio: 0.09043015440017256
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.87121e+10
  max_constraint_violation: 721.811
  feasible: false
  evaluations: 1074
  seconds: 0.222131
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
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
  constraint.periodicity: -1.51293
  constraint.eigenvalue: -0.401343
  constraint.phase_velocity: 721.811
  constraint.torque_q31: 2.86046
  constraint.torque_q32: 0.4626
  constraint.torque_q41: -0.0850898
  constraint.torque_q42: -0.950785
  constraint.normal_force: 0.344093
  constraint.friction+: -0.486003
  constraint.friction-: 1.13802
  constraint.torso: 0.121526
  constraint.reach: -0.4
  constraint.clearance: 0.270741
  constraint.corner_current_back: -4.6082
  constraint.corner_target_near: -1.50651
  constraint.clearance_mid: -3.79209
  constraint.swing_descent: -21.7405
  constraint.impact_friction+: -0.588031
  constraint.impact_friction-: -0.407905
  constraint.liftoff: -0.195301
  constraint.speed_min: 0.999997
