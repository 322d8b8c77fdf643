format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40901356857009902
  theta_minus: 0.34006471589933956
bezier:
  degree: 5
  coefficients:
    q31: [-1.2231659040893519, -1.850816371546854, -0.76334999359273636, 0.55818978079739145, 0.19756763482614931, -0.03862875926077014]
    q32: [-0.03862875926077014, -0.5380114889439036, 1.078605643558018, -1.5, -1.5, -1.2231659040893519]
    q41: [0.94446802243495276, 1.3254529270146069, 0, 0, 1.6093625997831706e-20, 0.073550301716666558]
    q42: [0.073550301716666558, 0.21747918095525648, 1.8, 1.5476353928313542, 1.8, 0.94446802243495276]
properties:
  dtheta_plus: 0.64617116623533555
  step_length: 0.54999999999999982
  step_height: 0.10000000000000001
  step_duration: 1.4421879959213639
  speed: 0.38136498262046892
  max_abs_torque: 113.58689927635398
  min_normal_force_mg: 1.071964369032955
  max_friction_ratio: 0.40004805015711586
  swing_clearance_mid: 0.23227773777904412
  cost_of_transport: 0.59761547379544255
  torque_cost: 6944.7017211847369
  zero_dynamics_eigenvalue: 0.45660245184166742
  impact_friction_ratio: 0.035933008936978497
  liftoff_velocity: 0.10087841762497063
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6944.7
  max_constraint_violation: 3.35063e-06
  feasible: true
  evaluations: 4713
  seconds: 0.847035
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -3.35063e-06
  constraint.eigenvalue: -0.443398
  constraint.phase_velocity: -1.17155
  constraint.torque_q31: -0.750906
  constraint.torque_q32: -0.782954
  constraint.torque_q41: -0.426575
  constraint.torque_q42: -0.969472
  constraint.normal_force: -0.871964
  constraint.friction+: -0.184977
  constraint.friction-: -0.194691
  constraint.torso: -8.0698e-10
  constraint.clearance: 1.24429e-10
  constraint.corner_current_back: -3.89531
  constraint.corner_target_near: -1.68182
  constraint.clearance_mid: -3.64555
  constraint.swing_descent: -15.0185
  constraint.impact_friction+: -0.535587
  constraint.impact_friction-: -0.463768
  constraint.liftoff: -0.111138
  constraint.speed_min: -0.271282
