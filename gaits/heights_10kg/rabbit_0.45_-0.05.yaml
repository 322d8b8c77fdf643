format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18855571322872722
  theta_minus: 0.38887995450893387
bezier:
  degree: 5
  coefficients:
    q31: [-0.20773489158781364, 0.026738736872703811, 0.096953508783400921, 0.088607008660844658, 0.27490541215207387, 0.31187731656982598]
    q32: [0.31187731656982598, 0.21267128167402782, -0.23715123700579996, -0.84796308172760004, -0.55130659975886631, -0.20773489158781364]
    q41: [0.15693242044378738, -0.048563725376511241, 0, 2.5885168049413808e-17, 0.013073047672064644, 0.27257933960383035]
    q42: [0.27257933960383035, 0.68694764330794889, 1.8, 1.8, 1.0780915005087974, 0.15693242044378738]
properties:
  dtheta_plus: 1.0895133176153537
  step_length: 0.44999999999999996
  step_height: -0.050000000000000003
  step_duration: 0.63339287690973067
  speed: 0.71045952110404398
  max_abs_torque: 13.994177354754406
  min_normal_force_mg: 0.30999871272091217
  max_friction_ratio: 0.50002543726961224
  swing_clearance_mid: 0.21607701846458899
  cost_of_transport: 0.13054825001025511
  torque_cost: 65.74245534051758
  zero_dynamics_eigenvalue: 0.49889787109298434
  impact_friction_ratio: 0.31292316636293088
  liftoff_velocity: 0.67925468546705203
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 65.7425
  max_constraint_violation: 7.83237e-06
  feasible: true
  evaluations: 783
  seconds: 0.129588
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 4.98868e-07
  constraint.eigenvalue: -0.401102
  constraint.phase_velocity: -10.2076
  constraint.torque_q31: -0.997241
  constraint.torque_q32: -0.997976
  constraint.torque_q41: -0.999286
  constraint.torque_q42: -0.991296
  constraint.normal_force: -0.109999
  constraint.friction+: 7.83237e-06
  constraint.friction-: -0.310007
  constraint.torso: -0.894772
  constraint.clearance: 8.27504e-07
  constraint.corner_previous_front: -0.505967
  constraint.corner_current_front: -3.11669
  constraint.clearance_mid: -3.32154
  constraint.swing_descent: -3.41387
  constraint.impact_friction+: -0.775825
  constraint.impact_friction-: -0.17854
  constraint.liftoff: -0.386666
