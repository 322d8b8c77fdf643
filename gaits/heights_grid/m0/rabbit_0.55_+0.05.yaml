format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37821007331361922
  theta_minus: 0.34554962918087506
bezier:
  degree: 5
  coefficients:
    q31: [-1.1562574003210395, -1.497275059029014, -0.78592330998079718, 0.71147781106689056, -0.075917763653724463, -0.12438428039245158]
    q32: [-0.12438428039245158, -0.44504699269450115, -0.76068743198811317, -0.44805830403851915, -1.5, -1.1562574003210395]
    q41: [0.66726486809249463, 0.8882297874229419, 7.2932622477052574e-16, 4.7790807787184316e-19, 5.0287458900270464e-15, 0.051038033224307326]
    q42: [0.051038033224307326, 0.20495620281836679, 1.7999999999992518, 1.8, 1.8, 0.66726486809249463]
properties:
  dtheta_plus: 0.80236121700428609
  step_length: 0.55000000000000016
  step_height: 0.050000000000000003
  step_duration: 1.2265196331727921
  speed: 0.44842331514681605
  max_abs_torque: 45.956864080281427
  min_normal_force_mg: 0.52001726271240767
  max_friction_ratio: 0.49999904416483271
  swing_clearance_mid: 0.21582210809796742
  cost_of_transport: 0.25671969285820834
  torque_cost: 1279.4865449692684
  zero_dynamics_eigenvalue: 0.43245809089421366
  impact_friction_ratio: 0.30567785914297452
  liftoff_velocity: 0.28061899084596109
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1279.48
  max_constraint_violation: 5.07109e-06
  feasible: true
  evaluations: 613
  seconds: 0.0974973
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -5.07109e-06
  constraint.eigenvalue: -0.467542
  constraint.phase_velocity: -2.81555
  constraint.torque_q31: -0.90709
  constraint.torque_q32: -0.97372
  constraint.torque_q41: -0.949091
  constraint.torque_q42: -0.989774
  constraint.normal_force: -0.320016
  constraint.friction+: -2.03208e-09
  constraint.friction-: -0.295979
  constraint.torso: 3.77425e-07
  constraint.reach: -0.4
  constraint.clearance: -2.25098e-07
  constraint.corner_current_back: -4.20548
  constraint.corner_target_near: -1.34669e-07
  constraint.clearance_mid: -3.31644
  constraint.swing_descent: -10.2097
  constraint.impact_friction+: -0.770485
  constraint.impact_friction-: -0.185834
  constraint.liftoff: -0.226917
  constraint.speed_min: -0.494806
