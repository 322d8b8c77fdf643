format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22057560515830671
  theta_minus: 0.42041687018030416
bezier:
  degree: 5
  coefficients:
    q31: [-0.25737607396263473, -0.0012340715948027658, 0.060478516489055549, 0.076802823975989615, 0.25586290207985557, 0.38573360992419387]
    q32: [0.38573360992419387, 0.36431160348436253, -0.1649147583699726, -0.87437946126322552, -0.6714299880090433, -0.25737607396263473]
    q41: [0.15981328315730878, -0.039862904207322192, 0, 3.862899049909157e-17, 9.8290828165022083e-18, 0.15557886606087329]
    q42: [0.15557886606087329, 0.45626721426952799, 1.8, 1.7999999999999998, 1.1834537421046343, 0.15981328315730878]
properties:
  dtheta_plus: 1.1884178321278605
  step_length: 0.49999999999999989
  step_height: -0.050000000000000003
  step_duration: 0.69395128797562533
  speed: 0.72051166798549426
  max_abs_torque: 21.234408180403484
  min_normal_force_mg: 0.60178334027382507
  max_friction_ratio: 0.50001340024062724
  swing_clearance_mid: 0.21662529447078385
  cost_of_transport: 0.14729656194702856
  torque_cost: 82.3424688744836
  zero_dynamics_eigenvalue: 0.50891199997907022
  impact_friction_ratio: 0.33546645938306774
  liftoff_velocity: 0.64834900985545718
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 82.3425
  max_constraint_violation: 8.00824e-06
  feasible: true
  evaluations: 799
  seconds: 0.130337
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: 5.57087e-07
  constraint.eigenvalue: -0.391088
  constraint.phase_velocity: -9.73758
  constraint.torque_q31: -0.998005
  constraint.torque_q32: -0.996706
  constraint.torque_q41: -0.999119
  constraint.torque_q42: -0.97996
  constraint.normal_force: -0.401784
  constraint.friction+: 8.00824e-06
  constraint.friction-: -0.347598
  constraint.torso: -0.917232
  constraint.clearance: 9.84149e-07
  constraint.corner_previous_front: -0.594011
  constraint.corner_current_front: -3.1907
  constraint.clearance_mid: -3.33251
  constraint.swing_descent: -2.67529
  constraint.impact_friction+: -0.792085
  constraint.impact_friction-: -0.15599
  constraint.liftoff: -0.338156
  constraint.speed_min: -1.4017
