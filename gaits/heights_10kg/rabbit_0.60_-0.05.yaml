format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2987227674112094
  theta_minus: 0.47449069870269217
bezier:
  degree: 5
  coefficients:
    q31: [-0.48941193911091696, -0.39295499445484611, -0.023374959014576081, 0.055481555241378065, 0.15192741256452769, 0.36073306443399955]
    q32: [0.36073306443399955, 0.28759814578714421, 0.33604189444863553, -0.86729293395677831, -0.89070889589779367, -0.48941193911091696]
    q41: [0.17718602946694448, 0.1105986442532671, 0, 0, 3.8920316893387846e-17, 0.023322954604914608]
    q42: [0.023322954604914608, 0.22469735211649253, 0.90858667621719469, 1.7999999999999998, 1.2229969314012739, 0.17718602946694448]
properties:
  dtheta_plus: 1.0387366461977308
  step_length: 0.60000000000000009
  step_height: -0.050000000000000003
  step_duration: 0.95827317440494064
  speed: 0.62612626130600224
  max_abs_torque: 21.820528844028296
  min_normal_force_mg: 0.59193503066412578
  max_friction_ratio: 0.50001093813189823
  swing_clearance_mid: 0.16017900449730693
  cost_of_transport: 0.14265780062679723
  torque_cost: 228.61850224858159
  zero_dynamics_eigenvalue: 0.45908849812852504
  impact_friction_ratio: 0.42042473412147185
  liftoff_velocity: 0.55655909429234973
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 228.619
  max_constraint_violation: 6.47268e-06
  feasible: true
  evaluations: 750
  seconds: 0.202807
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 8.47607e-07
  constraint.eigenvalue: -0.440912
  constraint.phase_velocity: -5.48184
  constraint.torque_q31: -0.978839
  constraint.torque_q32: -0.991741
  constraint.torque_q41: -0.999138
  constraint.torque_q42: -0.988561
  constraint.normal_force: -0.391935
  constraint.friction+: 6.47268e-06
  constraint.friction-: -0.348715
  constraint.clearance: 1.3647e-06
  constraint.corner_previous_front: -0.671411
  constraint.corner_current_front: -2.28109
  constraint.clearance_mid: -2.20358
  constraint.swing_descent: -2.10606
  constraint.impact_friction+: -0.848486
  constraint.impact_friction-: -0.0733558
  constraint.liftoff: -0.281636
