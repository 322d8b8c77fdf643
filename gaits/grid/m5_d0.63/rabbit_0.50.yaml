format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30233790161207841
  theta_minus: 0.33710860505594931
bezier:
  degree: 5
  coefficients:
    q31: [-0.61375191915039751, -0.5233921840612844, -0.16234988983359036, 0.027213557826831571, 0.0016797901658019226, 0.15997299396850764]
    q32: [0.15997299396850764, 0.16771747063996609, 0.44950001017927255, -0.84407407200524931, -0.98791899199455757, -0.61375191915039751]
    q41: [0.30508557241287315, 0.32242155872118866, 1.2715127190558683e-17, 4.6990902023667131e-18, 2.4733612830081446e-18, 0.036528759511118274]
    q42: [0.036528759511118274, 0.17921460158049002, 9.9899959956145793e-17, 1.8, 1.1942861011059158, 0.30508557241287315]
properties:
  dtheta_plus: 0.97418479987832785
  step_length: 0.5
  step_duration: 0.99644573029183603
  speed: 0.50178347380098809
  max_abs_torque: 31.113402634700215
  min_normal_force_mg: 0.56775130056553302
  max_friction_ratio: 0.55958122991983961
  swing_clearance_mid: 0.08429274046474905
  cost_of_transport: 0.15480315671049499
  torque_cost: 391.89232488126885
  zero_dynamics_eigenvalue: 0.56580192201300261
  impact_friction_ratio: 0.40647225304892121
  liftoff_velocity: 0.44673773839031317
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.63 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 391.889
  max_constraint_violation: 4.79136e-06
  feasible: true
  evaluations: 767
  seconds: 0.33048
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
  constraint.periodicity: -4.79136e-06
  constraint.eigenvalue: -0.334198
  constraint.phase_velocity: -2.96346
  constraint.torque_q31: -0.956975
  constraint.torque_q32: -0.970988
  constraint.torque_q41: -0.987408
  constraint.torque_q42: -0.99497
  constraint.normal_force: -0.367749
  constraint.friction+: -0.0229465
  constraint.friction-: -0.434982
  constraint.clearance: -0.0543561
  constraint.clearance_mid: -0.685855
  constraint.swing_descent: -3.50709
  constraint.impact_friction+: -0.932391
  constraint.impact_friction-: -0.179283
  constraint.liftoff: -0.284205
