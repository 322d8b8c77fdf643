format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17219051457672663
  theta_minus: 0.62941146395463676
bezier:
  degree: 5
  coefficients:
    q31: [-0.16970119219203181, 0.059803732381505936, 0.17946719422177951, 0.28345467646773631, 0.41598864719488504, 0.52237216815422405]
    q32: [0.52237216815422405, 0.42056155538432521, -0.088991979318079145, -0.6843049197782346, -0.51339108933231781, -0.16970119219203181]
    q41: [0.142199989233875, -0.01730773672640501, 2.4174240905298927e-17, 0, 0.17167011702933796, 0.36125722560409002]
    q42: [0.36125722560409002, 0.76084685059059431, 1.8, 1.8, 1.2153183240196004, 0.142199989233875]
properties:
  dtheta_plus: 1.2719796172731068
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 0.60461368087375145
  speed: 0.99236920860427114
  max_abs_torque: 30.35482214797678
  min_normal_force_mg: 0.19883697361490302
  max_friction_ratio: 0.50004643829960838
  swing_clearance_mid: 0.24190023881821196
  cost_of_transport: 0.16239134231653848
  torque_cost: 97.171529157674229
  zero_dynamics_eigenvalue: 0.32610990204609142
  impact_friction_ratio: 0.2959847433303926
  liftoff_velocity: 0.79250492254517024
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 97.1715
  max_constraint_violation: 9.64646e-06
  feasible: true
  evaluations: 461
  seconds: 0.0746208
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: 4.81768e-07
  constraint.eigenvalue: -0.57389
  constraint.phase_velocity: -22.6112
  constraint.torque_q31: -0.996751
  constraint.torque_q32: -0.995966
  constraint.torque_q41: -0.998866
  constraint.torque_q42: -0.959048
  constraint.normal_force: 1.48598e-06
  constraint.friction+: 9.64646e-06
  constraint.friction-: -0.170777
  constraint.torso: -0.877351
  constraint.reach: -0.4
  constraint.clearance: 3.08956e-07
  constraint.corner_previous_front: -0.151201
  constraint.corner_current_front: -3.58707
  constraint.clearance_mid: -3.838
  constraint.swing_descent: -4.2003
  constraint.impact_friction+: -0.763253
  constraint.impact_friction-: -0.195626
  constraint.liftoff: -0.301677
  constraint.speed_min: -2.3079
