format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33937619974276056
  theta_minus: 0.36597471701885692
bezier:
  degree: 5
  coefficients:
    q31: [-0.72822312057296246, -0.77448237955330634, -0.19677287138389971, 0.15040663934146484, -0.078024898292402847, 0.11034161913244714]
    q32: [0.11034161913244714, 0.0068953878208107694, 0.21077626927689522, -0.3650042221910576, -1.1671003893698546, -0.72822312057296246]
    q41: [0.279723280672108, 0.36126778009623528, 0, 0, 0, 0.013295634784523634]
    q42: [0.013295634784523634, 0.16483948454913255, 0.90920928723352223, 0.97652484945709006, 1.3196515152212274, 0.279723280672108]
properties:
  dtheta_plus: 0.88403098737224706
  step_length: 0.54999999999999993
  step_duration: 1.174141230344157
  speed: 0.46842746493008114
  max_abs_torque: 46.724372715622614
  min_normal_force_mg: 0.60798088864606026
  max_friction_ratio: 0.49999965129845769
  swing_clearance_mid: 0.10324269209935338
  cost_of_transport: 0.17881458556276389
  torque_cost: 802.24718041841913
  zero_dynamics_eigenvalue: 0.53605995827256858
  impact_friction_ratio: 0.41402722351155624
  liftoff_velocity: 0.42190107151421136
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 802.24
  max_constraint_violation: 5.76881e-06
  feasible: true
  evaluations: 2636
  seconds: 0.411153
  nlopt_status: 3
  settings.step_length: 0.55
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -5.76881e-06
  constraint.eigenvalue: -0.36394
  constraint.phase_velocity: -1.95595
  constraint.torque_q31: -0.923338
  constraint.torque_q32: -0.902969
  constraint.torque_q41: -0.993515
  constraint.torque_q42: -0.972791
  constraint.normal_force: -0.407977
  constraint.friction+: 6.99383e-07
  constraint.friction-: -0.410891
  constraint.torso: -0.521991
  constraint.reach: -0.4
  constraint.clearance: -0.0876176
  constraint.clearance_mid: -1.06485
  constraint.swing_descent: -3.21705
  constraint.impact_friction+: -0.844507
  constraint.impact_friction-: -0.0794337
  constraint.liftoff: -0.261454
  constraint.speed_min: -0.561478
