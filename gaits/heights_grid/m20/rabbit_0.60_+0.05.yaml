format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4701782867592586
  theta_minus: 0.30754681976324505
bezier:
  degree: 5
  coefficients:
    q31: [-1.0864493818292813, -1.0533592858635203, -0.43659289650777267, -0.30957382563105806, -0.87826124492351143, -0.29654979036196194]
    q32: [-0.29654979036196194, 0.22695753937031804, 0.013707280208393128, -1.2972611165126413, -1.5, -1.0864493818292813]
    q41: [0.2566908865009726, 0.64882207352358168, 7.2493314790759295e-18, 2.4665950942718336e-15, 0.70809680516634288, 0.2323419166113411]
    q42: [0.2323419166113411, -0.40538940747780827, 1.8, 1.0802583742180198, 0.43876446011564985, 0.2566908865009726]
properties:
  dtheta_plus: 1.5617898358074154
  step_length: 0.60000000000000009
  step_height: 0.050000000000000003
  step_duration: 0.94379004451711279
  speed: 0.63573461437282719
  max_abs_torque: 149.99262731042674
  min_normal_force_mg: 1.295977104286147
  max_friction_ratio: 0.46072214918322457
  swing_clearance_mid: 0.089801946847181346
  cost_of_transport: 0.42795722157351335
  torque_cost: 3253.9851568557788
  zero_dynamics_eigenvalue: 0.79614872755600619
  impact_friction_ratio: 0.38499505467888606
  liftoff_velocity: 0.41520873701449929
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3253.97
  max_constraint_violation: 4.13438e-06
  feasible: true
  evaluations: 783
  seconds: 0.124849
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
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
  constraint.periodicity: -4.13438e-06
  constraint.eigenvalue: -0.103851
  constraint.phase_velocity: -4.88594
  constraint.torque_q31: -7.30079e-05
  constraint.torque_q32: -0.714149
  constraint.torque_q41: -0.93375
  constraint.torque_q42: -0.894476
  constraint.normal_force: -1.09889
  constraint.friction+: -0.132213
  constraint.friction-: -0.0565587
  constraint.torso: -0.108429
  constraint.reach: -0.4
  constraint.clearance: -5.08408e-07
  constraint.corner_current_back: -1.10752
  constraint.corner_target_near: -7.19678e-06
  constraint.clearance_mid: -0.796039
  constraint.swing_descent: -3.69
  constraint.impact_friction+: -0.825901
  constraint.impact_friction-: -0.107326
  constraint.liftoff: -0.185871
  constraint.speed_min: -1.11919
