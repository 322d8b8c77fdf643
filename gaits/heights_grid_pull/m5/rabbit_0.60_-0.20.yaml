format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29385510584981278
  theta_minus: 0.57812383301567882
bezier:
  degree: 5
  coefficients:
    q31: [-0.1809426961740393, -0.88585257784324067, 0.33802360312749524, 0.98709494249876195, 0.2978783153119422, 0.17092541964887703]
    q32: [0.17092541964887703, -0.62907620940263098, -0.43911119400405935, -0.21763276914375854, -0.2110690466064476, -0.1809426961740393]
    q41: [0.095523925264271711, -0.038088015562004904, 0.019465055933584063, 0.40415002465759664, 0.98982528393280311, 1.1357455713494222]
    q42: [1.1357455713494222, 1.1430273865602349, 1.7998570182798306, 1.7993916825692269, 0.39548885909093984, 0.095523925264271711]
properties:
  dtheta_plus: 0.5236789563919394
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 1.6076261179449594
  speed: 0.37322110738470998
  max_abs_torque: 80.714908793152873
  min_normal_force_mg: 0.90660433093155368
  max_friction_ratio: 0.49930256277658597
  swing_clearance_mid: 0.17110667456273226
  cost_of_transport: 0.45684050662506115
  torque_cost: 4161.8405082731633
  zero_dynamics_eigenvalue: 0.45698048154562543
  impact_friction_ratio: 0.23963920809469275
  liftoff_velocity: 0.29820665662222234
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4161.82
  max_constraint_violation: 5.83367e-06
  feasible: true
  evaluations: 1768
  seconds: 0.443814
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -3.81517e-06
  constraint.eigenvalue: -0.44302
  constraint.phase_velocity: -0.274864
  constraint.torque_q31: -0.866064
  constraint.torque_q32: -0.992811
  constraint.torque_q41: -0.710449
  constraint.torque_q42: -0.990301
  constraint.normal_force: -0.707246
  constraint.friction+: -0.000677519
  constraint.friction-: -0.368168
  constraint.torso: -0.19598
  constraint.contact_pull: 5.83367e-06
  constraint.reach: -0.4
  constraint.clearance: 4.04637e-08
  constraint.corner_previous_front: 1.12067e-06
  constraint.corner_current_front: -3.38621
  constraint.clearance_mid: -2.42213
  constraint.swing_descent: -5.94784
  constraint.touchdown_forward: -6.78839e-08
  constraint.impact_friction+: -0.719275
  constraint.impact_friction-: -0.253192
  constraint.liftoff: -0.164995
  constraint.speed_min: -0.244211
