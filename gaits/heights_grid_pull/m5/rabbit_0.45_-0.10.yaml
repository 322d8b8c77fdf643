format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24494317558006087
  theta_minus: 0.3620328043098629
bezier:
  degree: 5
  coefficients:
    q31: [-0.20219480612063045, -0.19983310280780742, -0.26384504362738065, 0.61464249841450846, -0.036950394267538968, -0.021589599697006925]
    q32: [-0.021589599697006925, -0.080356858606860787, -0.73241457904728213, -0.18706029276169042, -0.29801857583925645, -0.20219480612063045]
    q41: [0.03268040026117397, 0.021425673685099619, 0, 0.10928958896166603, 0.73514642317537704, 0.88542194719377432]
    q42: [0.88542194719377432, 0.95786143845551708, 1.4268696169512529, 0.70934256140836194, 0, 0.03268040026117397]
properties:
  dtheta_plus: 0.73579941340110011
  step_length: 0.44999999999999996
  step_height: -0.10000000000000001
  step_duration: 1.3961200456613809
  speed: 0.32232185290830234
  max_abs_torque: 54.227058110546622
  min_normal_force_mg: 0.89511968090961724
  max_friction_ratio: 0.50000347156108049
  swing_clearance_mid: 0.066145261186263293
  cost_of_transport: 0.26938667409911587
  torque_cost: 2000.7522819087169
  zero_dynamics_eigenvalue: 0.52496284968722595
  impact_friction_ratio: 0.18058115842845424
  liftoff_velocity: 0.37198073654900343
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2000.75
  max_constraint_violation: 3.37921e-06
  feasible: true
  evaluations: 3026
  seconds: 0.774341
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 1.82415e-07
  constraint.eigenvalue: -0.375037
  constraint.phase_velocity: -1.87217e-05
  constraint.torque_q31: -0.933183
  constraint.torque_q32: -0.987935
  constraint.torque_q41: -0.869308
  constraint.torque_q42: -0.986126
  constraint.normal_force: -0.696174
  constraint.friction+: 3.37921e-06
  constraint.friction-: -0.391515
  constraint.torso: -0.708139
  constraint.contact_pull: 1.59218e-07
  constraint.reach: -0.261334
  constraint.clearance: 1.14937e-06
  constraint.corner_previous_front: 1.48763e-10
  constraint.corner_current_front: -1.09442
  constraint.clearance_mid: -0.322905
  constraint.swing_descent: -5.81284
  constraint.touchdown_forward: -3.14051
  constraint.impact_friction+: -0.669749
  constraint.impact_friction-: -0.314335
  constraint.liftoff: -0.265142
  constraint.speed_min: -0.0744034
