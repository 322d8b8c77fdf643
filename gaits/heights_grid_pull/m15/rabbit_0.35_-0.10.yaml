format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1865232617095135
  theta_minus: 0.28709852544909142
bezier:
  degree: 5
  coefficients:
    q31: [-0.19307206827584433, -0.11473383618087118, -0.20753867723970645, 0.4632916293748639, -0.10473407400862073, -0.11889237943876073]
    q32: [-0.11889237943876073, -0.2155894565129835, -0.80068557468761636, -0.67352515517992262, -0.46893866470411144, -0.19307206827584433]
    q41: [0.14038219126659573, -0.0080683908797438142, 0, 0.078232662880972817, 0.73506825038569223, 0.93926638790963857]
    q42: [0.93926638790963857, 1.1145325492101903, 1.3075859716477753, 1.6503518039953855, 0.5615009295966662, 0.14038219126659573]
properties:
  dtheta_plus: 0.5571615435669659
  step_length: 0.35000000000000003
  step_height: -0.10000000000000001
  step_duration: 1.1666585820977171
  speed: 0.30000207890356451
  max_abs_torque: 65.671532155358207
  min_normal_force_mg: 1.0810907799123057
  max_friction_ratio: 0.38015808908012499
  swing_clearance_mid: 0.14081509766712064
  cost_of_transport: 0.48567950059377463
  torque_cost: 3141.7514816944454
  zero_dynamics_eigenvalue: 0.50256467599452725
  impact_friction_ratio: 0.12068296686327315
  liftoff_velocity: 0.38239961198858019
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3141.75
  max_constraint_violation: 3.37933e-06
  feasible: true
  evaluations: 2159
  seconds: 0.348119
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.69778e-07
  constraint.eigenvalue: -0.397435
  constraint.phase_velocity: -0.433988
  constraint.torque_q31: -0.954636
  constraint.torque_q32: -0.988361
  constraint.torque_q41: -0.810445
  constraint.torque_q42: -0.997555
  constraint.normal_force: -0.88333
  constraint.friction+: -0.143049
  constraint.friction-: -0.539207
  constraint.torso: -0.77864
  constraint.contact_pull: 2.8735e-06
  constraint.reach: -0.4
  constraint.clearance: 2.44049e-07
  constraint.corner_previous_front: 3.37933e-06
  constraint.corner_current_front: -2.50934
  constraint.clearance_mid: -1.8163
  constraint.swing_descent: -7.11456
  constraint.touchdown_forward: -9.81612e-07
  constraint.impact_friction+: -0.616212
  constraint.impact_friction-: -0.376585
  constraint.liftoff: -0.32137
  constraint.speed_min: -7.84891e-06
