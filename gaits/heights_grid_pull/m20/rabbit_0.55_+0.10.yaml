format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41260407658743453
  theta_minus: 0.33535970129249165
bezier:
  degree: 5
  coefficients:
    q31: [-1.2134239311149897, -1.8711366236115463, -0.72858327620200414, 0.51316259829665289, 0.20888343207587817, -0.026219624262426466]
    q32: [-0.026219624262426466, -0.53467476492338339, 1.2302570073619958, -1.5, -1.5, -1.2134239311149897]
    q41: [0.92913624922733851, 1.3202864821922693, 6.5640776781245232e-23, 7.2681953595772625e-17, 2.4318133867207952e-16, 0.050655191282064478]
    q42: [0.050655191282064478, 0.16537852310928811, 1.8, 1.8, 1.7062222005116201, 0.92913624922733851]
properties:
  dtheta_plus: 0.6183761385550347
  step_length: 0.55000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.4796248176944067
  speed: 0.37171585216921788
  max_abs_torque: 114.9373521757726
  min_normal_force_mg: 1.2085989422112935
  max_friction_ratio: 0.38515315599862598
  swing_clearance_mid: 0.26550978288683341
  cost_of_transport: 0.66144540168961119
  torque_cost: 8332.0594996629807
  zero_dynamics_eigenvalue: 0.47206796593903655
  impact_friction_ratio: 0.0068312352075502519
  liftoff_velocity: 0.091203262801382384
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height 0.1 m, degree 5, started from gaits/heights_grid_pull/m15/rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8332.05
  max_constraint_violation: 3.40171e-06
  feasible: true
  evaluations: 443
  seconds: 0.0721327
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -3.40171e-06
  constraint.eigenvalue: -0.427932
  constraint.phase_velocity: -1.02936
  constraint.torque_q31: -0.694572
  constraint.torque_q32: -0.796453
  constraint.torque_q41: -0.412859
  constraint.torque_q42: -0.9716
  constraint.normal_force: -1.0086
  constraint.friction+: -0.271206
  constraint.friction-: -0.239803
  constraint.torso: 9.30786e-10
  constraint.contact_pull: -0.83185
  constraint.reach: -0.4
  constraint.clearance: -1.86975e-10
  constraint.corner_current_back: -4.26663
  constraint.corner_target_near: -1.81295
  constraint.clearance_mid: -4.3102
  constraint.swing_descent: -15.1276
  constraint.touchdown_forward: 8.63093e-10
  constraint.impact_friction+: -0.493157
  constraint.impact_friction-: -0.506819
  constraint.liftoff: -0.104382
  constraint.speed_min: -0.239121
