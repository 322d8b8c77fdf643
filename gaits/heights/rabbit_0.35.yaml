format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2004994182031456
  theta_minus: 0.24324100564528262
bezier:
  degree: 5
  coefficients:
    q31: [-0.3848609426041244, -0.18134964024849851, -0.080474774956058898, 0.10404738790612836, 0.087494005303173597, 0.15476923617815891]
    q32: [0.15476923617815891, 0.1574916257390957, -0.19446841320722583, -0.7172953848488216, -0.71208594760681698, -0.3848609426041244]
    q41: [0.29619594290219153, 0.078512718966645911, 1.2778674773013612e-20, 0, 7.9435005345760284e-21, 0.10441643303448134]
    q42: [0.10441643303448134, 0.25783885471767809, 1.3030260269901324, 1.8, 1.1440027367044809, 0.29619594290219153]
properties:
  dtheta_plus: 0.89679676348506676
  step_length: 0.34999999999999987
  step_duration: 0.77447193717907403
  speed: 0.45192082914564352
  max_abs_torque: 14.150228921356897
  min_normal_force_mg: 0.70489188128231062
  max_friction_ratio: 0.35168557648858728
  swing_clearance_mid: 0.15953071907988836
  cost_of_transport: 0.12876206846945473
  torque_cost: 109.66188024048799
  zero_dynamics_eigenvalue: 0.67512152779078183
  impact_friction_ratio: 0.38265281373606475
  liftoff_velocity: 0.4428936212983996
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.661
  max_constraint_violation: 5.77332e-06
  feasible: true
  evaluations: 598
  seconds: 0.0924231
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -5.77332e-06
  constraint.eigenvalue: -0.224878
  constraint.phase_velocity: -3.10055
  constraint.torque_q31: -0.991101
  constraint.torque_q32: -0.995453
  constraint.torque_q41: -0.99706
  constraint.torque_q42: -0.994306
  constraint.normal_force: -0.504888
  constraint.friction+: -0.182139
  constraint.friction-: -0.335629
  constraint.clearance: -4.73328e-07
  constraint.clearance_mid: -2.19061
  constraint.swing_descent: -4.42562
  constraint.impact_friction+: -0.917757
  constraint.impact_friction-: -0.202993
  constraint.liftoff: -0.382932
