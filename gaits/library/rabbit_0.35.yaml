format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20049940829495658
  theta_minus: 0.24324101694604955
bezier:
  degree: 5
  coefficients:
    q31: [-0.38486048149266655, -0.18134969518433577, -0.080475070959776171, 0.10404871423603325, 0.087494769600322986, 0.15476971958832231]
    q32: [0.15476971958832231, 0.15749182354442012, -0.19447117500181119, -0.71729388425329477, -0.71208502974811116, -0.38486048149266655]
    q41: [0.29619601976872628, 0.078513251029798864, 4.3772742738245419e-18, 1.4164462990565242e-20, 1.0695409092372844e-18, 0.10441646808876079]
    q42: [0.10441646808876079, 0.25783890605390691, 1.3030311875780907, 1.8, 1.1440025531223783, 0.29619601976872628]
properties:
  dtheta_plus: 0.89679590048953339
  step_length: 0.34999999999999998
  step_duration: 0.77447254572289048
  speed: 0.45192047404767716
  max_abs_torque: 14.150262176055094
  min_normal_force_mg: 0.70489295324321166
  max_friction_ratio: 0.35168567981344517
  swing_clearance_mid: 0.15953108638025931
  cost_of_transport: 0.12876189287780215
  torque_cost: 109.66188040230276
  zero_dynamics_eigenvalue: 0.67512173675920661
  impact_friction_ratio: 0.38265295467443172
  liftoff_velocity: 0.44289299549101668
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --out gaits/library (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: c1e80fb-dirty
  date: 2026-12-13T13:41:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.661
  max_constraint_violation: 5.77587e-06
  feasible: true
  evaluations: 598
  seconds: 0.154144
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
  constraint.periodicity: -5.77587e-06
  constraint.eigenvalue: -0.224878
  constraint.phase_velocity: -3.10055
  constraint.torque_q31: -0.991101
  constraint.torque_q32: -0.995453
  constraint.torque_q41: -0.99706
  constraint.torque_q42: -0.994306
  constraint.normal_force: -0.504889
  constraint.friction+: -0.182139
  constraint.friction-: -0.335629
  constraint.clearance: -4.73447e-07
  constraint.clearance_mid: -2.19062
  constraint.swing_descent: -4.42562
  constraint.impact_friction+: -0.917757
  constraint.impact_friction-: -0.202993
  constraint.liftoff: -0.382932
