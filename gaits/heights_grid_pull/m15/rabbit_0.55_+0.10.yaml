format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40675067901778889
  theta_minus: 0.34262511743856155
bezier:
  degree: 5
  coefficients:
    q31: [-1.1965164404488928, -1.870632913482321, -0.77114164987291012, 0.62305391872692362, 0.26609415876710801, -0.0021093907191780947]
    q32: [-0.0021093907191780947, -0.54994804986541057, 1.02229965406057, -1.5, -1.5, -1.1965164404488928]
    q41: [0.95144650925175389, 1.3175904876330975, 3.1464012548322957e-20, 5.3190589790802774e-18, 1.6770427325630638e-16, 0.061384002705025115]
    q42: [0.061384002705025115, 0.19052030489590324, 1.8, 1.8, 1.8, 0.95144650925175389]
properties:
  dtheta_plus: 0.62023912154040994
  step_length: 0.55000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.4623420340141551
  speed: 0.37610899995142738
  max_abs_torque: 108.51856742890845
  min_normal_force_mg: 1.0778433036889736
  max_friction_ratio: 0.38841258538269596
  swing_clearance_mid: 0.24920224593364573
  cost_of_transport: 0.6106577592280712
  torque_cost: 6971.3923861229841
  zero_dynamics_eigenvalue: 0.46331124976879512
  impact_friction_ratio: 0.019566841043968754
  liftoff_velocity: 0.10101948089846152
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height 0.1 m, degree 5, started from gaits/heights_grid_pull/m10/rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6971.39
  max_constraint_violation: 3.43759e-06
  feasible: true
  evaluations: 582
  seconds: 0.149241
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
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
  constraint.periodicity: -3.43759e-06
  constraint.eigenvalue: -0.436689
  constraint.phase_velocity: -1.2577
  constraint.torque_q31: -0.76266
  constraint.torque_q32: -0.819445
  constraint.torque_q41: -0.476607
  constraint.torque_q42: -0.974589
  constraint.normal_force: -0.877843
  constraint.friction+: -0.244784
  constraint.friction-: -0.210608
  constraint.torso: 1.83785e-09
  constraint.contact_pull: -0.701478
  constraint.reach: -0.399446
  constraint.clearance: -8.43147e-10
  constraint.corner_current_back: -4.35652
  constraint.corner_target_near: -2.16413
  constraint.clearance_mid: -3.98404
  constraint.swing_descent: -16.2641
  constraint.touchdown_forward: -2.1191e-10
  constraint.impact_friction+: -0.480341
  constraint.impact_friction-: -0.519467
  constraint.liftoff: -0.11618
  constraint.speed_min: -0.253772
