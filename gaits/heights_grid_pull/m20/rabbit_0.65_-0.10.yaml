format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27095047002389316
  theta_minus: 0.57622150762995972
bezier:
  degree: 5
  coefficients:
    q31: [-0.013168278691861546, 0.11764693872250809, 0.018493931403075006, 0.32576127582923975, 0.68892574571382392, 0.82928111445000585]
    q32: [0.82928111445000585, 0.79309542045554748, -0.48888320720260892, -1.2958928302856678, -0.13625091383199925, -0.013168278691861546]
    q41: [0.00055118128481911922, -0.076761756662319047, 0, 0, 2.9121331539781747e-16, 0.0099963503087901369]
    q42: [0.0099963503087901369, 0.17242456344052728, 1.8, 1.8000018, 9.8971141205455096e-17, 0.00055118128481911922]
properties:
  dtheta_plus: 1.0727809609415722
  step_length: 0.65000000000000013
  step_height: -0.10000000000000001
  step_duration: 1.253439976478266
  speed: 0.51857289714524335
  max_abs_torque: 72.950188923127143
  min_normal_force_mg: 1.1525614674942188
  max_friction_ratio: 0.48447436814822986
  swing_clearance_mid: 0.12053244932399304
  cost_of_transport: 0.298951192325764
  torque_cost: 1674.9336408839345
  zero_dynamics_eigenvalue: 0.47587776910094814
  impact_friction_ratio: 0.26313338188301355
  liftoff_velocity: 0.56901311967770762
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1674.93
  max_constraint_violation: 9.96558e-06
  feasible: true
  evaluations: 3026
  seconds: 0.488114
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.67642e-06
  constraint.eigenvalue: -0.424122
  constraint.phase_velocity: -1.4175
  constraint.torque_q31: -0.763736
  constraint.torque_q32: -0.92672
  constraint.torque_q41: -0.932419
  constraint.torque_q42: -0.988365
  constraint.normal_force: -0.954162
  constraint.friction+: -0.0213509
  constraint.friction-: -0.410849
  constraint.torso: -0.567392
  constraint.contact_pull: 9.96558e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0689377
  constraint.corner_previous_front: -8.08743e-07
  constraint.corner_current_front: -2.11595
  constraint.clearance_mid: -1.41065
  constraint.swing_descent: -5.22303
  constraint.touchdown_forward: -3.32621e-06
  constraint.impact_friction+: -0.738011
  constraint.impact_friction-: -0.229069
  constraint.liftoff: -0.319841
  constraint.speed_min: -0.728613
