format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39043032073281297
  theta_minus: 0.38261238934781494
bezier:
  degree: 5
  coefficients:
    q31: [-0.8826844707588537, -0.75931855080806177, -0.29402196561725763, -0.3952954352709766, -0.65697946419076014, -0.14402395565926951]
    q32: [-0.14402395565926951, 0.28378349645403639, 0.72282360813724267, -1.5, -1.3919992838656856, -0.8826844707588537]
    q41: [0.17158367440158317, 0.31862280556250328, 6.2340989643206064e-17, 3.2310707047725727e-17, 0.6854543972178555, 0.23456322305078955]
    q42: [0.23456322305078955, -0.25767580734447015, 0, 1.6037972333653612, 0.96690381540030701, 0.17158367440158317]
properties:
  dtheta_plus: 1.6532022202004155
  step_length: 0.495
  step_duration: 0.79709238348444089
  speed: 0.62100706299078856
  max_abs_torque: 40.488685297115239
  min_normal_force_mg: 0.86790445019850493
  max_friction_ratio: 0.39635147857733943
  swing_clearance_mid: 0.051397936640660447
  cost_of_transport: 0.18693348178218896
  torque_cost: 518.25992378226147
  zero_dynamics_eigenvalue: 0.65481906687447766
  impact_friction_ratio: 0.39356089874291772
  liftoff_velocity: 0.47384068378207389
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 518.257
  max_constraint_violation: 3.11356e-06
  feasible: true
  evaluations: 480
  seconds: 0.155951
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -3.11356e-06
  constraint.eigenvalue: -0.245181
  constraint.phase_velocity: -7.65723
  constraint.torque_q31: -0.92714
  constraint.torque_q32: -0.98439
  constraint.torque_q41: -0.979366
  constraint.torque_q42: -0.995571
  constraint.normal_force: -0.667903
  constraint.friction+: -0.176747
  constraint.friction-: -0.286006
  constraint.clearance: 7.29128e-07
  constraint.clearance_mid: -0.253608
  constraint.swing_descent: -1.61971
  constraint.impact_friction+: -0.924537
  constraint.impact_friction-: -0.192097
  constraint.liftoff: -0.202441
