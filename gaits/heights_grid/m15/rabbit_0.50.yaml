format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30530202017400659
  theta_minus: 0.33340076982107203
bezier:
  degree: 5
  coefficients:
    q31: [-0.62484425093189555, -0.55145146478945517, -0.13982360860991594, 0.17668649675963707, -0.038058012706536304, 0.1368588945255331]
    q32: [0.1368588945255331, 0.090988590217979615, 0.21846204888921089, -0.32275113597333105, -1.0734724888302087, -0.62484425093189555]
    q41: [0.27361373295417513, 0.22037452564225013, 1.5617169965001163e-21, 0, 3.2822526706104138e-21, 0.027613022029475045]
    q42: [0.027613022029475045, 0.16942716209029304, 0.97654626809044898, 1.0091823989366318, 1.3344143079731707, 0.27361373295417513]
properties:
  dtheta_plus: 0.89281834922698666
  step_length: 0.5
  step_duration: 1.1421530035205631
  speed: 0.43776971951989274
  max_abs_torque: 42.993091690992799
  min_normal_force_mg: 0.64377640347962595
  max_friction_ratio: 0.49998782711091405
  swing_clearance_mid: 0.11004272116655828
  cost_of_transport: 0.17703839533703916
  torque_cost: 546.71683080415028
  zero_dynamics_eigenvalue: 0.58182844357089614
  impact_friction_ratio: 0.39317578293069394
  liftoff_velocity: 0.43117139912607183
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 546.715
  max_constraint_violation: 1.81269e-06
  feasible: true
  evaluations: 2210
  seconds: 0.339717
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.81269e-06
  constraint.eigenvalue: -0.318172
  constraint.phase_velocity: -1.5707
  constraint.torque_q31: -0.955461
  constraint.torque_q32: -0.917848
  constraint.torque_q41: -0.990225
  constraint.torque_q42: -0.959785
  constraint.normal_force: -0.443775
  constraint.friction+: -7.35607e-06
  constraint.friction-: -0.401569
  constraint.torso: -0.666488
  constraint.reach: -0.4
  constraint.clearance: -0.0769368
  constraint.clearance_mid: -1.20085
  constraint.swing_descent: -3.28762
  constraint.impact_friction+: -0.831235
  constraint.impact_friction-: -0.099416
  constraint.liftoff: -0.287368
  constraint.speed_min: -0.459249
