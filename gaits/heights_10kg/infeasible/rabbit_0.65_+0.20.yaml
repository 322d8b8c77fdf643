format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59686058774545558
  theta_minus: 0.35771910664583073
bezier:
  degree: 5
  coefficients:
    q31: [-1.6002686449034018, -2.21041384426045, -0.36859609884136701, 0.60496457514771429, -0.47278161867531371, -0.13882119416445121]
    q32: [-0.13882119416445121, 0.11477457130272239, 1.5, -1.4999999999971037, -1.5, -1.6002686449034018]
    q41: [1.2, 1.4930054579222285, 0, 0, 1.7782630149472229, 0.18626448730467132]
    q42: [0.18626448730467132, -1.3099109187341538, 1.8, 1.3322272473511596, 1.7999999999995187, 1.2]
properties:
  dtheta_plus: 0.74137545676811045
  step_length: 0.64999999999999991
  step_height: 0.20000000000000001
  step_duration: 720708.23756468785
  speed: 9.0189062108736972e-07
  max_abs_torque: 109.65966398785967
  min_normal_force_mg: 0.48750406505640592
  max_friction_ratio: 0.52852607092384984
  swing_clearance_mid: 0.10852825117378284
  cost_of_transport: 1.02723300342677
  torque_cost: 5279108938.9964447
  zero_dynamics_eigenvalue: 0.50126781899661021
  impact_friction_ratio: 0.18197863130294042
  liftoff_velocity: 0.033484623502208571
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:28:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.32761e+09
  max_constraint_violation: 22.2658
  feasible: false
  evaluations: 581
  seconds: 0.142807
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.219661
  constraint.eigenvalue: -0.398732
  constraint.phase_velocity: 22.2658
  constraint.torque_q31: -0.434357
  constraint.torque_q32: -0.719657
  constraint.torque_q41: 0.0303685
  constraint.torque_q42: -0.923524
  constraint.normal_force: 0.00176169
  constraint.friction+: -0.242562
  constraint.friction-: 0.0576087
  constraint.torso: 3.14775e-11
  constraint.clearance: 0.0699435
  constraint.corner_current_back: -2.11544
  constraint.corner_target_near: -0.382575
  constraint.clearance_mid: -1.17057
  constraint.swing_descent: -9.66599
  constraint.impact_friction+: -0.670959
  constraint.impact_friction-: -0.312883
  constraint.liftoff: -0.0476625
