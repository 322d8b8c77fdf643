format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37971958760521807
  theta_minus: 0.39095982775188709
bezier:
  degree: 5
  coefficients:
    q31: [-0.89808334129932044, -1.2881610971653426, -0.53434326401067012, 0.31918663411425147, -0.13207933774494673, -0.042831478073962592]
    q32: [-0.042831478073962592, -0.20700261357761521, -0.42406887269517296, -0.79560688598327312, -0.93842274473608767, -0.89808334129932044]
    q41: [0.19222376590519591, 0.81744999521400996, 2.2135353191919021e-21, 0, 3.9175273810511391e-21, 0.023078870168690577]
    q42: [0.023078870168690577, 0.16441047975558515, 1.4963027872944585, 1.6594873167986572, 0.075912889656355426, 0.19222376590519591]
properties:
  dtheta_plus: 0.95036436185922901
  step_length: 0.60000000000000009
  step_duration: 1.118493318150813
  speed: 0.53643592703081178
  max_abs_torque: 40.998101957123012
  min_normal_force_mg: 0.58421827185824071
  max_friction_ratio: 0.59999996658860544
  swing_clearance_mid: 0.11361737042799946
  cost_of_transport: 0.14187921989558555
  torque_cost: 827.34809510360321
  zero_dynamics_eigenvalue: 0.50603669221051983
  impact_friction_ratio: 0.27356958745250304
  liftoff_velocity: 0.40635202198387593
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --touchdown-forward 0 --out gaits/touchdown (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 2431fc5
  date: 2026-12-22T10:09:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 827.347
  max_constraint_violation: 1.09618e-06
  feasible: true
  evaluations: 2159
  seconds: 0.357422
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -1.09618e-06
  constraint.eigenvalue: -0.393963
  constraint.phase_velocity: -3.64205
  constraint.torque_q31: -0.925415
  constraint.torque_q32: -0.960624
  constraint.torque_q41: -0.988699
  constraint.torque_q42: -0.944854
  constraint.normal_force: -0.384218
  constraint.friction+: 1.7176e-07
  constraint.friction-: -0.287738
  constraint.clearance: -0.0848344
  constraint.clearance_mid: -1.27235
  constraint.swing_descent: -4.69347
  constraint.touchdown_forward: 2.48782e-12
  constraint.impact_friction+: -0.842608
  constraint.impact_friction-: -0.314861
  constraint.liftoff: -0.259137
