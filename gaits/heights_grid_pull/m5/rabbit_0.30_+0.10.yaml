format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2656501471280327
  theta_minus: 0.15339525348330421
bezier:
  degree: 5
  coefficients:
    q31: [-1.1288830239033147, -1.9130115944816093, -0.28924898952340022, -0.63187424578875839, 0.12967564942114365, -0.42769589480929693]
    q32: [-0.42769589480929693, -1.4239804023981359, 0.75456734362475297, -1.4922643257810686, -1.466894177720419, -1.1288830239033147]
    q41: [1.0558012270226291, 1.3614596777653172, 0, 0.41601297794504627, 1.9999999999999999e-06, 0.49151777005726727]
    q42: [0.49151777005726727, 1.2465860874049377, 1.8, 1.8, 1.8, 1.0558012270226291]
properties:
  dtheta_plus: 0.24451786198214992
  step_length: 0.29999999999999999
  step_height: 0.10000000000000001
  step_duration: 0.99998844544044951
  speed: 0.30000346640791797
  max_abs_torque: 75.678661183955882
  min_normal_force_mg: 0.7399369952574294
  max_friction_ratio: 0.19209746777071321
  swing_clearance_mid: 0.29628560600507697
  cost_of_transport: 1.1367056131394997
  torque_cost: 10179.676079334386
  zero_dynamics_eigenvalue: 0.47952424891214879
  impact_friction_ratio: 0.31774630843230089
  liftoff_velocity: 0.11618430848145839
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height 0.1 m, degree 5, started from gaits/heights_grid_pull/m10/rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10179.6
  max_constraint_violation: 3.34989e-06
  feasible: true
  evaluations: 2441
  seconds: 0.609331
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 2.79692e-06
  constraint.eigenvalue: -0.420476
  constraint.phase_velocity: -0.494717
  constraint.torque_q31: -0.806888
  constraint.torque_q32: -0.950976
  constraint.torque_q41: -0.746946
  constraint.torque_q42: -0.994289
  constraint.normal_force: -0.539938
  constraint.friction+: -0.285533
  constraint.friction-: -0.311545
  constraint.torso: -5.36416e-08
  constraint.contact_pull: -4.39052e-06
  constraint.reach: 3.34989e-06
  constraint.clearance: 7.2093e-07
  constraint.corner_current_back: -4.79602
  constraint.corner_target_near: -2.12717
  constraint.clearance_mid: -4.92571
  constraint.swing_descent: -30.9124
  constraint.touchdown_forward: -17.257
  constraint.impact_friction+: -0.173696
  constraint.impact_friction-: -0.77935
  constraint.liftoff: -0.289009
  constraint.speed_min: 3.86696e-07
