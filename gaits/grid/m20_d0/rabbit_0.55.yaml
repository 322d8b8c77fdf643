format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34005197153633154
  theta_minus: 0.36512462558694975
bezier:
  degree: 5
  coefficients:
    q31: [-1.0760951299021215, -1.1322307917626679, -0.54970915155240008, 0.10374262304977451, -0.37179359921508864, -0.24547363437081576]
    q32: [-0.24547363437081576, -0.31726606374736288, 0.12523599375134628, -0.80716166684188861, -1.4999999999999998, -1.0760951299021215]
    q41: [0.27208631673158001, 0.3982416533847366, 2.2091676897523363e-16, 0, 1.8119597947691087e-16, 0.021196519915531085]
    q42: [0.021196519915531085, 0.13137054404579801, 0, 1.8, 1.3359892253865873, 0.27208631673158001]
properties:
  dtheta_plus: 1.0368142786435308
  step_length: 0.54999999999999993
  step_duration: 1.1533487039749748
  speed: 0.47687225737059807
  max_abs_torque: 57.442607817601427
  min_normal_force_mg: 1.049472869466862
  max_friction_ratio: 0.59139352691771474
  swing_clearance_mid: 0.086479092498644716
  cost_of_transport: 0.17900687163428064
  torque_cost: 859.99741193700117
  zero_dynamics_eigenvalue: 0.5203393397475724
  impact_friction_ratio: 0.36732447995457612
  liftoff_velocity: 0.47636778191061574
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 859.992
  max_constraint_violation: 2.12461e-06
  feasible: true
  evaluations: 428
  seconds: 0.241138
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.12461e-06
  constraint.eigenvalue: -0.379661
  constraint.phase_velocity: -1.81982
  constraint.torque_q31: -0.853348
  constraint.torque_q32: -0.923366
  constraint.torque_q41: -0.964873
  constraint.torque_q42: -0.997875
  constraint.normal_force: -0.849472
  constraint.friction+: -0.00903169
  constraint.friction-: -0.587387
  constraint.clearance: -0.0798342
  constraint.clearance_mid: -0.729582
  constraint.swing_descent: -3.7722
  constraint.impact_friction+: -0.908005
  constraint.impact_friction-: -0.218407
  constraint.liftoff: -0.312578
