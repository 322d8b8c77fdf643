format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20313394678459695
  theta_minus: 0.24015547804318452
bezier:
  degree: 5
  coefficients:
    q31: [-0.36922883339285889, -0.13846661455758535, -0.040590629613900434, 0.060354130537198465, 0.066929331219314325, 0.16655318533796215]
    q32: [0.16655318533796215, 0.18877374374351602, -0.16609731682410139, -0.78592628287401423, -0.76432413563624391, -0.36922883339285889]
    q41: [0.27229554936811473, 0.026045388224488514, 1.7785559584036914e-17, 3.9720667872756302e-18, 0, 0.087310361562035546]
    q42: [0.087310361562035546, 0.22835986580145118, 1.4195280279773004, 1.8, 1.2135957274769527, 0.27229554936811473]
properties:
  dtheta_plus: 0.88395632492091003
  step_length: 0.34999999999999987
  step_duration: 0.82699560838706665
  speed: 0.4232186923974402
  max_abs_torque: 17.638355421907228
  min_normal_force_mg: 0.85751825601015119
  max_friction_ratio: 0.32249876755187568
  swing_clearance_mid: 0.16953320682066808
  cost_of_transport: 0.15925388018273229
  torque_cost: 141.89668601163572
  zero_dynamics_eigenvalue: 0.69890359252742107
  impact_friction_ratio: 0.3324679073561328
  liftoff_velocity: 0.43555939062077026
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 141.894
  max_constraint_violation: 9.86838e-06
  feasible: true
  evaluations: 564
  seconds: 0.115273
  nlopt_status: 3
  settings.step_length: 0.35
  settings.speed: free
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
  constraint.periodicity: -9.86838e-06
  constraint.eigenvalue: -0.201096
  constraint.phase_velocity: -2.31039
  constraint.torque_q31: -0.990576
  constraint.torque_q32: -0.994568
  constraint.torque_q41: -0.997548
  constraint.torque_q42: -0.986172
  constraint.normal_force: -0.657507
  constraint.friction+: -0.170637
  constraint.friction-: -0.322402
  constraint.torso: -0.921592
  constraint.clearance: -1.06638e-07
  constraint.clearance_mid: -2.39066
  constraint.swing_descent: -4.36589
  constraint.impact_friction+: -0.789953
  constraint.impact_friction-: -0.158976
  constraint.liftoff: -0.370906
  constraint.speed_min: -0.410789
