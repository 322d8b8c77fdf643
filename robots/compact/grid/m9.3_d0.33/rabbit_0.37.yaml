format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27717209930739906
  theta_minus: 0.29239767253757804
bezier:
  degree: 5
  coefficients:
    q31: [-0.48881252521541479, -0.36404997005992157, -0.0076107520173543776, -0.037956075419734392, 0.007288527557300974, 0.16903842144330239]
    q32: [0.16903842144330239, 0.14729853893776848, 0.70517633939100599, -0.81955548653242172, -0.92833334113298771, -0.48881252521541479]
    q41: [0.1918396685294001, 0.17746227546564178, 5.2265850372971382e-17, 5.5319139450027118e-17, 4.5736814536416828e-17, 0.030039462484395391]
    q42: [0.030039462484395391, 0.249233766114552, 7.600770081103169e-17, 1.3041670932737581, 1.0645382811418684, 0.1918396685294001]
properties:
  dtheta_plus: 1.014890294745028
  step_length: 0.37
  step_duration: 0.98009284866563295
  speed: 0.37751525327803781
  max_abs_torque: 19.002513484444183
  min_normal_force_mg: 0.68679176628777949
  max_friction_ratio: 0.44923766015431826
  swing_clearance_mid: 0.049059628343550932
  cost_of_transport: 0.10691154794245336
  torque_cost: 199.56563652046145
  zero_dynamics_eigenvalue: 0.63436517393593594
  impact_friction_ratio: 0.2950470027540405
  liftoff_velocity: 0.35620727914263306
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.33 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 199.563
  max_constraint_violation: 4.62376e-06
  feasible: true
  evaluations: 539
  seconds: 0.17997
  nlopt_status: 3
  settings.step_length: 0.37
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.62376e-06
  constraint.eigenvalue: -0.265635
  constraint.phase_velocity: -1.49386
  constraint.torque_q31: -0.983951
  constraint.torque_q32: -0.98566
  constraint.torque_q41: -0.993487
  constraint.torque_q42: -0.998205
  constraint.normal_force: -0.486788
  constraint.friction+: -0.10354
  constraint.friction-: -0.498644
  constraint.clearance: 9.6516e-07
  constraint.clearance_mid: -0.196576
  constraint.swing_descent: -2.20598
  constraint.impact_friction+: -0.858461
  constraint.impact_friction-: -0.292488
  constraint.liftoff: -0.219956
