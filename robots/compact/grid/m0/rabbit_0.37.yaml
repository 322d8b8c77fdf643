format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27506302472761651
  theta_minus: 0.29490496034742741
bezier:
  degree: 5
  coefficients:
    q31: [-0.54630918337100431, -0.44288483045354521, -0.11440251849769607, -0.030591124106816834, -0.010496783560893735, 0.12501455483143806]
    q32: [0.12501455483143806, 0.10647148176538886, 0.47021897831081488, -0.83597911806418046, -0.92604175411966139, -0.54630918337100431]
    q41: [0.21884764668383008, 0.22207139232305792, 0, 1.2349316854494072e-17, 0, 0.033101046231560356]
    q42: [0.033101046231560356, 0.22527973326878539, 0, 1.4489064856304943, 1.0482278753142378, 0.21884764668383008]
properties:
  dtheta_plus: 1.063577158258088
  step_length: 0.37000000000000011
  step_duration: 0.8329670847181696
  speed: 0.44419522306237086
  max_abs_torque: 16.829117481924811
  min_normal_force_mg: 0.60895189370593306
  max_friction_ratio: 0.44628357587208001
  swing_clearance_mid: 0.050343141987270801
  cost_of_transport: 0.08671959219669946
  torque_cost: 131.53407151224835
  zero_dynamics_eigenvalue: 0.62519880890985646
  impact_friction_ratio: 0.30954057343084351
  liftoff_velocity: 0.36795824354337026
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 0 kg at 0 m) (step 0.37 m, degree 5, started from rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 131.533
  max_constraint_violation: 3.98563e-06
  feasible: true
  evaluations: 614
  seconds: 0.195932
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
  constraint.periodicity: -3.98563e-06
  constraint.eigenvalue: -0.274801
  constraint.phase_velocity: -3.606
  constraint.torque_q31: -0.987412
  constraint.torque_q32: -0.992827
  constraint.torque_q41: -0.995257
  constraint.torque_q42: -0.9993
  constraint.normal_force: -0.40895
  constraint.friction+: -0.0936049
  constraint.friction-: -0.376642
  constraint.clearance: 5.82933e-07
  constraint.clearance_mid: -0.227882
  constraint.swing_descent: -2.26105
  constraint.impact_friction+: -0.868867
  constraint.impact_friction-: -0.27747
  constraint.liftoff: -0.233631
