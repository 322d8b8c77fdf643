format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1726689144562224
  theta_minus: 0.2067035558714227
bezier:
  degree: 5
  coefficients:
    q31: [-0.30996754293214035, -0.067212437645682854, 0.025607223749470599, -0.020445194456517414, 0.078995353880353614, 0.13314262774429989]
    q32: [0.13314262774429989, 0.11009241546591736, -0.30175363773419722, -0.94664139792111945, -0.71272776134685167, -0.30996754293214035]
    q41: [0.26801704654558406, -0.014338324705517991, 1.9444845410714722e-19, 2.1923406765845519e-19, 5.2131890093231901e-19, 0.14054164584799381]
    q42: [0.14054164584799381, 0.36609988768289015, 1.7999999999999996, 1.8, 1.1954631234325406, 0.26801704654558406]
properties:
  dtheta_plus: 0.816309644910582
  step_length: 0.30000000000000004
  step_duration: 0.83413608026046338
  speed: 0.35965354706431529
  max_abs_torque: 22.411647964314547
  min_normal_force_mg: 0.91858249226874633
  max_friction_ratio: 0.28263391792734882
  swing_clearance_mid: 0.19750643744895957
  cost_of_transport: 0.23181424897458724
  torque_cost: 189.13611339183964
  zero_dynamics_eigenvalue: 0.71609354392005808
  impact_friction_ratio: 0.25209767652070486
  liftoff_velocity: 0.45065245865857118
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.63 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 189.134
  max_constraint_violation: 7.74968e-06
  feasible: true
  evaluations: 580
  seconds: 0.261726
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -7.74968e-06
  constraint.eigenvalue: -0.183906
  constraint.phase_velocity: -1.03294
  constraint.torque_q31: -0.994001
  constraint.torque_q32: -0.994357
  constraint.torque_q41: -0.99916
  constraint.torque_q42: -0.977676
  constraint.normal_force: -0.718566
  constraint.friction+: -0.340697
  constraint.friction-: -0.490745
  constraint.clearance: -4.20305e-07
  constraint.clearance_mid: -2.95013
  constraint.swing_descent: -5.61644
  constraint.impact_friction+: -0.826247
  constraint.impact_friction-: -0.337348
  constraint.liftoff: -0.375951
