format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22622189602983761
  theta_minus: 0.55610087182996437
bezier:
  degree: 5
  coefficients:
    q31: [-0.26590875393030922, -0.038301958087686022, 0.092680013425493951, 0.15684786054555092, 0.36603936538503873, 0.51413647431896381]
    q32: [0.51413647431896381, 0.41582386350666412, -0.10007077722447713, -0.79721226281202295, -0.67459610090479094, -0.26590875393030922]
    q41: [0.14895230514142538, -0.01931580395904936, 0, 2.2832051025925483e-16, 0, 0.15350738436248332]
    q42: [0.15350738436248332, 0.55045698137182641, 1.8, 1.7999999999999998, 1.2633426042977132, 0.14895230514142538]
properties:
  dtheta_plus: 1.2374536546038759
  step_length: 0.60000000000000009
  step_height: -0.10000000000000001
  step_duration: 0.68813963138218825
  speed: 0.87191606563169155
  max_abs_torque: 23.354324489747484
  min_normal_force_mg: 0.32234496151261732
  max_friction_ratio: 0.50002701708327413
  swing_clearance_mid: 0.23482382978704863
  cost_of_transport: 0.1569590766233829
  torque_cost: 101.78825644510684
  zero_dynamics_eigenvalue: 0.39179273703557088
  impact_friction_ratio: 0.34287485597149209
  liftoff_velocity: 0.71862444702767325
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 101.788
  max_constraint_violation: 8.74243e-06
  feasible: true
  evaluations: 613
  seconds: 0.0989131
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 7.10225e-07
  constraint.eigenvalue: -0.508207
  constraint.phase_velocity: -15.5751
  constraint.torque_q31: -0.994998
  constraint.torque_q32: -0.994437
  constraint.torque_q41: -0.999161
  constraint.torque_q42: -0.975759
  constraint.normal_force: -0.122345
  constraint.friction+: 8.74243e-06
  constraint.friction-: -0.322354
  constraint.torso: -0.942018
  constraint.reach: -0.4
  constraint.clearance: 9.72412e-07
  constraint.corner_previous_front: -0.332454
  constraint.corner_current_front: -3.45647
  constraint.clearance_mid: -3.69648
  constraint.swing_descent: -3.05146
  constraint.impact_friction+: -0.79731
  constraint.impact_friction-: -0.148631
  constraint.liftoff: -0.305743
  constraint.speed_min: -1.90638
