format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28056317951881582
  theta_minus: 0.29051562917225143
bezier:
  degree: 5
  coefficients:
    q31: [-0.47350701037065057, -0.44532395633933947, -0.38839242512138394, 0.32946319132821189, 0.026765050109280243, 0.16358714231341998]
    q32: [0.16358714231341998, 0.18845812405678047, -0.46742745650709716, -0.56626543015858644, -0.69794814124833826, -0.47350701037065057]
    q41: [0.15444068770177952, 0.25569888950258346, 0.0062710621137608592, 4.8704394467122269e-20, 0, 0.022409999715772854]
    q42: [0.022409999715772854, 0.10468714439570065, 1.322525342602944, 1.0618531448501811, 0.30400898099047879, 0.15444068770177952]
properties:
  dtheta_plus: 0.89328747353846771
  step_length: 0.45000000000000007
  step_duration: 1.1702668527578757
  speed: 0.38452768181848485
  max_abs_torque: 40.540062662805184
  min_normal_force_mg: 0.7706186048388256
  max_friction_ratio: 0.49999863648218557
  swing_clearance_mid: 0.066977718227849647
  cost_of_transport: 0.10528543248147232
  torque_cost: 530.20947664201799
  zero_dynamics_eigenvalue: 0.6734501472120894
  impact_friction_ratio: 0.2021677614364884
  liftoff_velocity: 0.35831666570253551
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 530.208
  max_constraint_violation: 9.73225e-06
  feasible: true
  evaluations: 5640
  seconds: 1.4127
  nlopt_status: 3
  settings.step_length: 0.45
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.42343e-06
  constraint.eigenvalue: -0.22655
  constraint.phase_velocity: -1.12213
  constraint.torque_q31: -0.926955
  constraint.torque_q32: -0.969753
  constraint.torque_q41: -0.980244
  constraint.torque_q42: -0.987223
  constraint.normal_force: -0.570617
  constraint.friction+: 3.22075e-07
  constraint.friction-: -0.302917
  constraint.torso: -0.741083
  constraint.contact_pull: 9.73225e-06
  constraint.reach: -0.4
  constraint.clearance: 5.82829e-07
  constraint.clearance_mid: -0.339554
  constraint.swing_descent: -3.92823
  constraint.touchdown_forward: -5.34252e-07
  constraint.impact_friction+: -0.688244
  constraint.impact_friction-: -0.291926
  constraint.liftoff: -0.286501
  constraint.speed_min: -0.281792
