format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30480950685494657
  theta_minus: 0.33400699213438678
bezier:
  degree: 5
  coefficients:
    q31: [-0.90920303172239536, -0.78915162333004296, -0.39273047883393869, -0.062674207166296222, -0.29650855036747414, -0.14462954095350178]
    q32: [-0.14462954095350178, -0.1444795858164456, 0.25359399761446511, -0.95818297339652814, -1.4305950693648373, -0.90920303172239536]
    q41: [0.27884079640857506, 0.1929885769907379, 0, 0, 5.7903172274303971e-18, 0.027326812849454617]
    q42: [0.027326812849454617, 0.13066833104027228, 0, 1.8, 1.5382996259678665, 0.27884079640857506]
properties:
  dtheta_plus: 1.0424724809608783
  step_length: 0.49999999999999994
  step_duration: 1.0080175686892632
  speed: 0.49602310071852784
  max_abs_torque: 38.608773446662191
  min_normal_force_mg: 1.1507377332730213
  max_friction_ratio: 0.47084774913552685
  swing_clearance_mid: 0.092118741431672979
  cost_of_transport: 0.21138219459268975
  torque_cost: 516.91973027241022
  zero_dynamics_eigenvalue: 0.56464608334713606
  impact_friction_ratio: 0.35394181722076501
  liftoff_velocity: 0.50858935033313246
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 516.917
  max_constraint_violation: 2.05903e-06
  feasible: true
  evaluations: 464
  seconds: 0.223366
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.05903e-06
  constraint.eigenvalue: -0.335354
  constraint.phase_velocity: -2.64987
  constraint.torque_q31: -0.933749
  constraint.torque_q32: -0.940113
  constraint.torque_q41: -0.984816
  constraint.torque_q42: -0.985753
  constraint.normal_force: -0.950737
  constraint.friction+: -0.14862
  constraint.friction-: -0.555451
  constraint.clearance: -0.0673696
  constraint.clearance_mid: -0.842375
  constraint.swing_descent: -4.14141
  constraint.impact_friction+: -0.899275
  constraint.impact_friction-: -0.231958
  constraint.liftoff: -0.348034
