format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12109768312792253
  theta_minus: 0.26772395753773137
bezier:
  degree: 5
  coefficients:
    q31: [-0.14702103017435772, 0.049842899831077675, 0.06979215685159737, 0.045708904891772595, 0.086614869441475895, 0.03517552640215485]
    q32: [0.03517552640215485, -0.10388142958090274, -0.4890137562042951, -0.81267625494590057, -0.41032151641230002, -0.14702103017435772]
    q41: [0.13965883822912725, -0.069744347765274495, 7.2368377431039285e-20, 2.932367916810561e-19, 0.2329679525361725, 0.55290900640740981]
    q42: [0.55290900640740981, 0.98440654758202806, 1.8, 1.7002376400089192, 0.83832481826092864, 0.13965883822912725]
properties:
  dtheta_plus: 0.75942691162786757
  step_length: 0.29999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.56697000154116606
  speed: 0.52912852388049636
  max_abs_torque: 14.080679950339224
  min_normal_force_mg: 0.19477502245238648
  max_friction_ratio: 0.31051275720639809
  swing_clearance_mid: 0.19867739227642725
  cost_of_transport: 0.1462629734742221
  torque_cost: 62.4763827371183
  zero_dynamics_eigenvalue: 0.46997762001746501
  impact_friction_ratio: 0.19956354499207213
  liftoff_velocity: 0.69740200779487882
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.4764
  max_constraint_violation: 5.99837e-06
  feasible: true
  evaluations: 1105
  seconds: 0.24388
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 2.29867e-07
  constraint.eigenvalue: -0.430022
  constraint.phase_velocity: -5.46074
  constraint.torque_q31: -0.999233
  constraint.torque_q32: -0.991188
  constraint.torque_q41: -0.998926
  constraint.torque_q42: -0.996909
  constraint.normal_force: 5.99837e-06
  constraint.friction+: -0.0410778
  constraint.friction-: -0.156852
  constraint.torso: -0.921464
  constraint.clearance: -2.2068e-08
  constraint.corner_previous_front: -0.56864
  constraint.corner_current_front: -2.58232
  constraint.clearance_mid: -2.97355
  constraint.swing_descent: -6.4089
  constraint.impact_friction+: -0.686036
  constraint.impact_friction-: -0.294627
  constraint.liftoff: -0.525938
