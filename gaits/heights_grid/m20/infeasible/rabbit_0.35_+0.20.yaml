format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46643743908325985
  theta_minus: 0.067102162953480732
bezier:
  degree: 5
  coefficients:
    q31: [-1.1975770337597986, -1.8073882747798646, -0.15164449716878611, 0.041644287542740674, 0.33999446013687101, -0.20979306021456445]
    q32: [-0.20979306021456445, -0.88814349242654533, 1.4999999999993334, -0.64475423098438622, -1.499999999999543, -1.1975770337597986]
    q41: [1.2000012, 1.3955671809866499, 0, 6.3696318655305669e-13, 0, 0.2915124569830127]
    q42: [0.2915124569830127, 0.61966033856067904, 1.8, 1.8, 1.7999999999999876, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999998
  step_height: 0.20000000000000001
  step_duration: 533539.60203673958
  speed: 6.5599629092930752e-07
  max_abs_torque: 86.64761551978188
  min_normal_force_mg: 0.48888496844992174
  max_friction_ratio: 0.44707856560353826
  swing_clearance_mid: 0.30566471938620998
  cost_of_transport: 1.3552953383229513
  torque_cost: 5124470288.5192909
  zero_dynamics_eigenvalue: 0.5181239476778019
  impact_friction_ratio: 0.24035291153442134
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.00284e+09
  max_constraint_violation: 101.856
  feasible: false
  evaluations: 437
  seconds: 0.10124
  nlopt_status: "stopped: nlopt roundoff-limited"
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
  constraint.periodicity: -1.80312
  constraint.eigenvalue: -0.381876
  constraint.phase_velocity: 101.856
  constraint.torque_q31: -0.822924
  constraint.torque_q32: -0.87879
  constraint.torque_q41: -0.330219
  constraint.torque_q42: -0.991054
  constraint.normal_force: -0.288885
  constraint.friction+: -0.284439
  constraint.friction-: -0.0452486
  constraint.torso: -0.447214
  constraint.reach: -0.0734405
  constraint.clearance: 0.270381
  constraint.corner_current_back: -4.79408
  constraint.corner_target_near: -1.48801
  constraint.clearance_mid: -5.11329
  constraint.swing_descent: -26.7365
  constraint.impact_friction+: -0.252457
  constraint.impact_friction-: -0.719852
  constraint.liftoff: -0.137742
  constraint.speed_min: 0.999998
