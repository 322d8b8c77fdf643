format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27305255143245849
  theta_minus: 0.29945216422273374
bezier:
  degree: 5
  coefficients:
    q31: [-0.48636223223668146, -0.33259314847879462, 0.0035888080161875294, -0.016237515389440432, 0.015091094592029605, 0.1947791600176772]
    q32: [0.1947791600176772, 0.2198488421257663, 0.63788766263909624, -0.92241954113974678, -0.92059720080798857, -0.48636223223668146]
    q41: [0.25131388114571152, 0.16963304576655247, 0, 5.348662846747328e-17, 3.569293276132706e-16, 0.034040527947378593]
    q42: [0.034040527947378593, 0.17790721763145045, 6.4677503487532288e-22, 1.8, 1.1634490524413135, 0.25131388114571152]
properties:
  dtheta_plus: 0.90090249101992037
  step_length: 0.45000000000000001
  step_duration: 1.0963387879378075
  speed: 0.41045706395779491
  max_abs_torque: 31.516408576901085
  min_normal_force_mg: 0.76735079328503775
  max_friction_ratio: 0.47404992699302267
  swing_clearance_mid: 0.081435652826671034
  cost_of_transport: 0.19401222483614072
  torque_cost: 488.68030482357648
  zero_dynamics_eigenvalue: 0.62387479471066498
  impact_friction_ratio: 0.34499702566345453
  liftoff_velocity: 0.41422601038539375
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.42 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 488.675
  max_constraint_violation: 6.11817e-06
  feasible: true
  evaluations: 500
  seconds: 0.236062
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -6.11817e-06
  constraint.eigenvalue: -0.276125
  constraint.phase_velocity: -1.01285
  constraint.torque_q31: -0.955853
  constraint.torque_q32: -0.968816
  constraint.torque_q41: -0.986192
  constraint.torque_q42: -0.988436
  constraint.normal_force: -0.567344
  constraint.friction+: -0.0966444
  constraint.friction-: -0.641762
  constraint.clearance: -0.0316409
  constraint.clearance_mid: -0.628713
  constraint.swing_descent: -3.27969
  constraint.impact_friction+: -0.893328
  constraint.impact_friction-: -0.24106
  constraint.liftoff: -0.267344
