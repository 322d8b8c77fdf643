format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26358349188319735
  theta_minus: 0.38365892625563369
bezier:
  degree: 5
  coefficients:
    q31: [-0.20736363986001566, -0.10353585800842102, -0.097944374056073494, 0.24562962787008769, 0.080746127447808805, 0.2201359635774337]
    q32: [0.2201359635774337, 0.30831169092938826, -0.24693650267603554, -0.86712805623982925, -0.35155086901703431, -0.20736363986001566]
    q41: [0.020219840351500741, 0.068669392906324456, 0, 0, 0.40855656033706489, 0.45970546975426413]
    q42: [0.45970546975426413, 0.48495845578078123, 0.99404079422129565, 1.2910275624324021, 1.1768015083452391e-15, 0.020219840351500741]
properties:
  dtheta_plus: 1.0234640476287755
  step_length: 0.49999999999999978
  step_height: -0.050000000000000003
  step_duration: 1.2481716961481
  speed: 0.40058591421598222
  max_abs_torque: 35.842584598902363
  min_normal_force_mg: 0.89307210609932319
  max_friction_ratio: 0.45064499118816681
  swing_clearance_mid: 0.061817901905517669
  cost_of_transport: 0.14723589646588242
  torque_cost: 780.91398270481602
  zero_dynamics_eigenvalue: 0.57038797771326877
  impact_friction_ratio: 0.2416899583954748
  liftoff_velocity: 0.46428887317259271
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 780.912
  max_constraint_violation: 2.87087e-06
  feasible: true
  evaluations: 596
  seconds: 0.146311
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: -1.72698e-06
  constraint.eigenvalue: -0.329612
  constraint.phase_velocity: -0.37588
  constraint.torque_q31: -0.96025
  constraint.torque_q32: -0.973223
  constraint.torque_q41: -0.943211
  constraint.torque_q42: -0.987493
  constraint.normal_force: -0.694438
  constraint.friction+: -0.0529697
  constraint.friction-: -0.31201
  constraint.torso: -0.88945
  constraint.contact_pull: 2.87087e-06
  constraint.reach: -0.4
  constraint.clearance: 3.97244e-10
  constraint.corner_previous_front: -0.00614013
  constraint.corner_current_front: -0.848006
  constraint.clearance_mid: -0.236358
  constraint.swing_descent: -4.15607
  constraint.touchdown_forward: 9.8359e-09
  constraint.impact_friction+: -0.720932
  constraint.impact_friction-: -0.251081
  constraint.liftoff: -0.304287
  constraint.speed_min: -0.335308
