format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20407991607552947
  theta_minus: 0.23905352174806785
bezier:
  degree: 5
  coefficients:
    q31: [-0.36610486407196902, -0.12604960518842473, -0.026305001885165186, 0.049682768423137298, 0.057489984355839865, 0.16825042099207824]
    q32: [0.16825042099207824, 0.19758875927563876, -0.15876387085259122, -0.80446275351096141, -0.78953092249015411, -0.36610486407196902]
    q41: [0.26342191271241683, 0.0065373014615613956, 0, 3.3665645289667366e-17, 0, 0.080978218231516949]
    q42: [0.080978218231516949, 0.21598810668550988, 1.4770966515374337, 1.8, 1.2514840840894548, 0.26342191271241683]
properties:
  dtheta_plus: 0.87905072648362215
  step_length: 0.34999999999999992
  step_duration: 0.84797077627673689
  speed: 0.41275007322395829
  max_abs_torque: 20.262617997427192
  min_normal_force_mg: 0.93752405180643128
  max_friction_ratio: 0.31128592553221535
  swing_clearance_mid: 0.175060978731223
  cost_of_transport: 0.17363671664322919
  torque_cost: 158.25887064319923
  zero_dynamics_eigenvalue: 0.70606142861262078
  impact_friction_ratio: 0.31639878104534802
  liftoff_velocity: 0.43207651229911681
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.21 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 158.256
  max_constraint_violation: 9.22779e-06
  feasible: true
  evaluations: 612
  seconds: 0.342692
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
  constraint.periodicity: -9.22779e-06
  constraint.eigenvalue: -0.193939
  constraint.phase_velocity: -2.04499
  constraint.torque_q31: -0.990394
  constraint.torque_q32: -0.993856
  constraint.torque_q41: -0.997852
  constraint.torque_q42: -0.981752
  constraint.normal_force: -0.737511
  constraint.friction+: -0.313017
  constraint.friction-: -0.444295
  constraint.clearance: 7.22001e-08
  constraint.clearance_mid: -2.50122
  constraint.swing_descent: -4.35535
  constraint.impact_friction+: -0.873709
  constraint.impact_friction-: -0.27039
  constraint.liftoff: -0.367928
