format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11083170996537316
  theta_minus: 0.66185666843365598
bezier:
  degree: 5
  coefficients:
    q31: [0.0083213849928118755, 0.23006077666000832, 0.28376878951692958, 0.49672803493238288, 0.45928827826520191, 0.50778283532784463]
    q32: [0.50778283532784463, 0.46777776464241211, -0.10647302860242883, -0.27252262949138845, -0.25373956659986086, 0.0083213849928118755]
    q41: [0.15446894905281675, -0.0085680315323686806, 5.3133053292282175e-18, 0.17692442083359242, 0.49749118462290548, 0.70092280518080952]
    q42: [0.70092280518080952, 0.95841775529087103, 1.8, 1.8, 1.1847636590555577, 0.15446894905281675]
properties:
  dtheta_plus: 1.2030640148323295
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.55967204886178012
  speed: 0.98271836358193987
  max_abs_torque: 32.816744180550756
  min_normal_force_mg: 0.19887095191807755
  max_friction_ratio: 0.34228355869214833
  swing_clearance_mid: 0.25137613970356687
  cost_of_transport: 0.20943209039965818
  torque_cost: 164.02674052888972
  zero_dynamics_eigenvalue: 0.2859972459128165
  impact_friction_ratio: 0.24799278810862135
  liftoff_velocity: 0.73272227835804882
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 164.027
  max_constraint_violation: 5.09473e-06
  feasible: true
  evaluations: 562
  seconds: 0.094932
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -5.09473e-06
  constraint.eigenvalue: -0.614003
  constraint.phase_velocity: -23.4786
  constraint.torque_q31: -0.9958
  constraint.torque_q32: -0.993454
  constraint.torque_q41: -0.994321
  constraint.torque_q42: -0.952136
  constraint.normal_force: 2.8916e-06
  constraint.friction+: -0.0353208
  constraint.friction-: -0.120829
  constraint.torso: -0.666111
  constraint.reach: -0.4
  constraint.clearance: -5.82722e-08
  constraint.corner_previous_front: -0.0432395
  constraint.corner_current_front: -3.61913
  constraint.clearance_mid: -4.02752
  constraint.swing_descent: -5.66883
  constraint.impact_friction+: -0.726001
  constraint.impact_friction-: -0.244598
  constraint.liftoff: -0.264151
  constraint.speed_min: -2.27574
