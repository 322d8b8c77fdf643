format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20555893259264901
  theta_minus: 0.65691178168737696
bezier:
  degree: 5
  coefficients:
    q31: [-0.2231964890104936, 0.0033121833447825322, 0.11623726001724938, 0.18777885766550076, 0.45119315624327366, 0.62476887824973515]
    q32: [0.62476887824973515, 0.47361871485723794, -0.11827826783867172, -0.83093115352601565, -0.66106117842140633, -0.2231964890104936]
    q41: [0.12766765311831696, -0.038067545805895497, 0, 2.4313419006444649e-17, 0.007795001078442291, 0.15667834715791146]
    q42: [0.15667834715791146, 0.63830609688050755, 1.8, 1.8, 1.3377732686897847, 0.12766765311831696]
properties:
  dtheta_plus: 1.254261227570191
  step_length: 0.64999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.66259977239419354
  speed: 0.98098433938685725
  max_abs_torque: 33.86913531327734
  min_normal_force_mg: 0.1999995483966078
  max_friction_ratio: 0.50004937838434704
  swing_clearance_mid: 0.23955556591733662
  cost_of_transport: 0.18132994156765639
  torque_cost: 116.00570067271998
  zero_dynamics_eigenvalue: 0.32268039827376693
  impact_friction_ratio: 0.29936563083510714
  liftoff_velocity: 0.74102715302241351
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 116.006
  max_constraint_violation: 9.93002e-06
  feasible: true
  evaluations: 546
  seconds: 0.113004
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: 6.90339e-07
  constraint.eigenvalue: -0.57732
  constraint.phase_velocity: -20.2553
  constraint.torque_q31: -0.993018
  constraint.torque_q32: -0.994417
  constraint.torque_q41: -0.999565
  constraint.torque_q42: -0.949017
  constraint.normal_force: 2.27912e-07
  constraint.friction+: 9.93002e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.915913
  constraint.reach: -0.4
  constraint.clearance: 8.42847e-07
  constraint.corner_previous_front: -0.163503
  constraint.corner_current_front: -3.69238
  constraint.clearance_mid: -3.79111
  constraint.swing_descent: -3.54378
  constraint.impact_friction+: -0.765787
  constraint.impact_friction-: -0.192206
  constraint.liftoff: -0.272403
  constraint.speed_min: -2.26995
