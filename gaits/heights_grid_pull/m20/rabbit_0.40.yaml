format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25070508352590271
  theta_minus: 0.25536845522083329
bezier:
  degree: 5
  coefficients:
    q31: [-0.39835091698636715, -0.26277107679546807, -0.051377008369649792, 0.08953187547795366, -0.013280785775613113, 0.13123408289026417]
    q32: [0.13123408289026417, 0.18299795089833665, -0.14851398585709807, -0.8101186681742073, -0.68535456770750169, -0.39835091698636715]
    q41: [0.12599272190512228, 0.12245435005054951, 2.3201039224177546e-15, 3.6841676865002112e-16, 5.5567055405776611e-16, 0.07896979964533167]
    q42: [0.07896979964533167, 0.22161615775245735, 1.6300947643284525, 1.0320136705690484, 0.32952699489109816, 0.12599272190512228]
properties:
  dtheta_plus: 0.91144685131755021
  step_length: 0.40000000000000002
  step_duration: 1.1676665645987876
  speed: 0.34256354692954727
  max_abs_torque: 47.776476199819058
  min_normal_force_mg: 0.89986352779762591
  max_friction_ratio: 0.49673422143346702
  swing_clearance_mid: 0.087816765259872753
  cost_of_transport: 0.14329667077173269
  torque_cost: 489.27014511416303
  zero_dynamics_eigenvalue: 0.69929647714896459
  impact_friction_ratio: 0.18827071660443451
  liftoff_velocity: 0.36548181680987613
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 489.269
  max_constraint_violation: 4.64065e-06
  feasible: true
  evaluations: 555
  seconds: 0.131361
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.3201e-06
  constraint.eigenvalue: -0.200704
  constraint.phase_velocity: -0.262464
  constraint.torque_q31: -0.898551
  constraint.torque_q32: -0.974397
  constraint.torque_q41: -0.971901
  constraint.torque_q42: -0.98971
  constraint.normal_force: -0.699862
  constraint.friction+: -0.00293758
  constraint.friction-: -0.424086
  constraint.torso: -0.830049
  constraint.contact_pull: 4.64065e-06
  constraint.reach: -0.4
  constraint.clearance: 7.82755e-10
  constraint.clearance_mid: -0.756335
  constraint.swing_descent: -3.63396
  constraint.touchdown_forward: -2.21348e-09
  constraint.impact_friction+: -0.676388
  constraint.impact_friction-: -0.306347
  constraint.liftoff: -0.289294
  constraint.speed_min: -0.141893
