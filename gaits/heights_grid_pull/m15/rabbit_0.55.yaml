format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34887963177189157
  theta_minus: 0.35358448741294574
bezier:
  degree: 5
  coefficients:
    q31: [-0.62312988364258692, -0.8704560712073921, -0.14265061815969812, 0.20395550221295997, -0.0023429794832695691, 0.13105541394456896]
    q32: [0.13105541394456896, -0.021006014909279558, 0.061269735370650301, -0.85727388846556551, -0.77688171933005556, -0.62312988364258692]
    q41: [0.11834609526457616, 0.4817920221602523, 0, 3.6740054087155277e-20, 0, 0.014903738459939085]
    q42: [0.014903738459939085, 0.14998722991643249, 1.6794509800994695, 1.0414651067135361, 0.14364503729629155, 0.11834609526457616]
properties:
  dtheta_plus: 0.8158968601533475
  step_length: 0.55000000000000004
  step_duration: 1.3272915036540425
  speed: 0.41437769961296844
  max_abs_torque: 48.308537578294519
  min_normal_force_mg: 0.94406396059365238
  max_friction_ratio: 0.49728108156499556
  swing_clearance_mid: 0.087879706117686696
  cost_of_transport: 0.1414249929085637
  torque_cost: 1099.0072263758318
  zero_dynamics_eigenvalue: 0.59325154181271533
  impact_friction_ratio: 0.28522996894656288
  liftoff_velocity: 0.37358581900655163
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1099
  max_constraint_violation: 4.48423e-06
  feasible: true
  evaluations: 7328
  seconds: 1.78932
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.21745e-06
  constraint.eigenvalue: -0.306748
  constraint.phase_velocity: -0.738073
  constraint.torque_q31: -0.896513
  constraint.torque_q32: -0.988189
  constraint.torque_q41: -0.987291
  constraint.torque_q42: -0.992989
  constraint.normal_force: -0.744063
  constraint.friction+: -0.00256616
  constraint.friction-: -0.356334
  constraint.torso: -0.548619
  constraint.contact_pull: 4.48423e-06
  constraint.reach: -0.4
  constraint.clearance: -1.63803e-06
  constraint.clearance_mid: -0.757594
  constraint.swing_descent: -4.5479
  constraint.touchdown_forward: -1.86287e-07
  constraint.impact_friction+: -0.755114
  constraint.impact_friction-: -0.206533
  constraint.liftoff: -0.266204
  constraint.speed_min: -0.381295
