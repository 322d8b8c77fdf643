format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10183798878329987
  theta_minus: 0.55636228711742064
bezier:
  degree: 5
  coefficients:
    q31: [-0.0041046040164041397, 0.21372270276121366, 0.18340410516398717, 0.38792590300820651, 0.24471162289870355, 0.22613180596647667]
    q32: [0.22613180596647667, 0.13840906738026731, -0.3960778913430999, -0.26800920955131746, -0.24793669086890738, -0.0041046040164041397]
    q41: [0.1619436880221572, -0.11496745064387881, 0, 0.33632494359223092, 0.75602506407766301, 1.0178714198578369]
    q42: [1.0178714198578369, 1.2915551485171741, 1.8, 1.8, 1.1216121726383017, 0.1619436880221572]
properties:
  dtheta_plus: 0.82347746171321989
  step_length: 0.45000000000000001
  step_height: -0.20000000000000001
  step_duration: 0.64091721237576937
  speed: 0.70211876247156435
  max_abs_torque: 30.585003691897889
  min_normal_force_mg: 0.19917269108206673
  max_friction_ratio: 0.27070654379226894
  swing_clearance_mid: 0.24464684235611728
  cost_of_transport: 0.27766984897210145
  torque_cost: 227.75931807325213
  zero_dynamics_eigenvalue: 0.23568621369313814
  impact_friction_ratio: 0.20408224110719228
  liftoff_velocity: 0.63984814348391428
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 227.759
  max_constraint_violation: 2.47174e-06
  feasible: true
  evaluations: 597
  seconds: 0.0972913
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 8.14635e-07
  constraint.eigenvalue: -0.664314
  constraint.phase_velocity: -10.0476
  constraint.torque_q31: -0.994958
  constraint.torque_q32: -0.995469
  constraint.torque_q41: -0.991193
  constraint.torque_q42: -0.958425
  constraint.normal_force: 2.47174e-06
  constraint.friction+: -0.0854979
  constraint.friction-: -0.0972097
  constraint.torso: -0.674143
  constraint.reach: -0.4
  constraint.clearance: 3.10344e-07
  constraint.corner_previous_front: -0.0814943
  constraint.corner_current_front: -3.51059
  constraint.clearance_mid: -3.89294
  constraint.swing_descent: -6.99335
  constraint.impact_friction+: -0.689863
  constraint.impact_friction-: -0.289941
  constraint.liftoff: -0.260061
  constraint.speed_min: -1.34039
