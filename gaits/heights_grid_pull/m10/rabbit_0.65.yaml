format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41629482222264452
  theta_minus: 0.42140707190510873
bezier:
  degree: 5
  coefficients:
    q31: [-0.79329724473348406, -1.7095435434219284, -0.39183186413477361, 0.66441846480843669, 0.14930201903667689, 0.1115168169262748]
    q32: [0.1115168169262748, -0.57376469550368125, -0.71343280156906097, -0.22055893749838118, -0.72369297075143002, -0.79329724473348406]
    q41: [0.13488610622801614, 0.83439611946264025, 8.830318475126081e-19, 0, 4.4384526436125338e-18, 0.00066177116400484943]
    q42: [0.00066177116400484943, 0.1878823497977315, 1.8, 0.79421836523905287, 0.072450860993083371, 0.13488610622801614]
properties:
  dtheta_plus: 0.65095014384582717
  step_length: 0.65000000000000002
  step_duration: 1.4526292139049282
  speed: 0.4474644966368832
  max_abs_torque: 63.44837153088946
  min_normal_force_mg: 0.80708382713194793
  max_friction_ratio: 0.38956973547917295
  swing_clearance_mid: 0.070549028754444076
  cost_of_transport: 0.24093126916801783
  torque_cost: 2062.4839167837326
  zero_dynamics_eigenvalue: 0.51634754353355039
  impact_friction_ratio: 0.34185414555409777
  liftoff_velocity: 0.32418447797248345
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2062.47
  max_constraint_violation: 8.76369e-06
  feasible: true
  evaluations: 2680
  seconds: 0.640306
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.51431e-06
  constraint.eigenvalue: -0.383652
  constraint.phase_velocity: -2.04679
  constraint.torque_q31: -0.821297
  constraint.torque_q32: -0.986718
  constraint.torque_q41: -0.984479
  constraint.torque_q42: -0.991555
  constraint.normal_force: -0.607083
  constraint.friction+: -0.0891263
  constraint.friction-: -0.332974
  constraint.torso: -0.0402266
  constraint.contact_pull: 8.76369e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0331591
  constraint.clearance_mid: -0.410981
  constraint.swing_descent: -5.39017
  constraint.touchdown_forward: -2.64645e-07
  constraint.impact_friction+: -0.796593
  constraint.impact_friction-: -0.149643
  constraint.liftoff: -0.246096
  constraint.speed_min: -0.491645
