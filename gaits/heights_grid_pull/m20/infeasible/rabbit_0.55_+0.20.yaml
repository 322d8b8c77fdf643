format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.61268897851506121
  theta_minus: 0.17333161225316709
bezier:
  degree: 5
  coefficients:
    q31: [-1.3296245469276788, -2.4810326977819264, -0.43133855173189095, -0.10885683826997498, 0.36959802704155548, -0.14524952688313408]
    q32: [-0.14524952688313408, -1.1859460375784496, 1.2116816426474897, -1.3191096945896492, -1.4999999971062123, -1.3296245469276788]
    q41: [0.91947162416720585, 1.3529762061215991, 9.5103257075068726e-09, 0.00098168382601296757, 2.5111522236609396e-08, 0.12276276561457304]
    q42: [0.12276276561457304, 0.36300867981173296, 1.799999999273675, 1.7999999958066204, 1.7996845449306933, 0.91947162416720585]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 786020.59076822631
  speed: 6.9972721638557987e-07
  max_abs_torque: 85.272003337196992
  min_normal_force_mg: 0.90127878940383332
  max_friction_ratio: 0.40768968556666757
  swing_clearance_mid: 0.24713154900636602
  cost_of_transport: 0.75252857105782289
  torque_cost: 3774493139.278635
  zero_dynamics_eigenvalue: 0.433242216330399
  impact_friction_ratio: 0.15606129901765411
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.11194e+09
  max_constraint_violation: 20.886
  feasible: false
  evaluations: 1463
  seconds: 0.266147
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -0.877456
  constraint.eigenvalue: -0.466758
  constraint.phase_velocity: 20.886
  constraint.torque_q31: 0.125481
  constraint.torque_q32: -0.876903
  constraint.torque_q41: -0.558947
  constraint.torque_q42: -0.980285
  constraint.normal_force: -0.69767
  constraint.friction+: -0.49998
  constraint.friction-: 0.065493
  constraint.torso: 0.105314
  constraint.contact_pull: -0.149062
  constraint.reach: -0.4
  constraint.clearance: 0.208595
  constraint.corner_current_back: -4.53464
  constraint.corner_target_near: -0.919049
  constraint.clearance_mid: -3.94263
  constraint.swing_descent: -17.6375
  constraint.touchdown_forward: 0.826642
  constraint.impact_friction+: -0.648215
  constraint.impact_friction-: -0.339825
  constraint.liftoff: -0.128906
  constraint.speed_min: 0.999996
