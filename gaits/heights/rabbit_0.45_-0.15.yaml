format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11801901347410261
  theta_minus: 0.50628530698324992
bezier:
  degree: 5
  coefficients:
    q31: [-0.047111676163267391, 0.16418940024049219, 0.15170500857415056, 0.35172111231673747, 0.25109035525751733, 0.24468174726583922]
    q32: [0.24468174726583922, 0.16238630361190162, -0.37518300370831725, -0.43285103670240316, -0.28984834068562548, -0.047111676163267391]
    q41: [0.15134334370301825, -0.050676390406591804, 4.5845631800359404e-17, 0.14379251469282045, 0.55175048464934029, 0.81636513775951003]
    q42: [0.81636513775951003, 1.1345630103636817, 1.8, 1.8, 1.0177837151452287, 0.15134334370301825]
properties:
  dtheta_plus: 0.94944948375599969
  step_length: 0.44999999999999996
  step_height: -0.14999999999999999
  step_duration: 0.59717387403377586
  speed: 0.75354937576279191
  max_abs_torque: 19.39445851699719
  min_normal_force_mg: 0.19672264751443347
  max_friction_ratio: 0.3671787793775535
  swing_clearance_mid: 0.23446868739315138
  cost_of_transport: 0.19774210496976594
  torque_cost: 132.10006103356213
  zero_dynamics_eigenvalue: 0.2951242263048563
  impact_friction_ratio: 0.23184525697405395
  liftoff_velocity: 0.71869258277169357
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.1
  max_constraint_violation: 7.27686e-06
  feasible: true
  evaluations: 647
  seconds: 0.102351
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -7.27686e-06
  constraint.eigenvalue: -0.604876
  constraint.phase_velocity: -12.3158
  constraint.torque_q31: -0.997514
  constraint.torque_q32: -0.993985
  constraint.torque_q41: -0.989816
  constraint.torque_q42: -0.983282
  constraint.normal_force: 2.95229e-06
  constraint.friction+: -0.0729471
  constraint.friction-: -0.14514
  constraint.clearance: -1.32866e-07
  constraint.corner_previous_front: -0.128446
  constraint.corner_current_front: -3.3327
  constraint.clearance_mid: -3.68937
  constraint.swing_descent: -6.14663
  constraint.impact_friction+: -0.810351
  constraint.impact_friction-: -0.358642
  constraint.liftoff: -0.320626
